"""Closed-form mu(I) laws and their fit to the EKT curve.

:class:`JopForterrePouliquen` is the law of Jop, Forterre & Pouliquen (2006), Nature 441, 727,
doi:10.1038/nature04801 (glass beads: mu_s = 0.38, mu_2 = 0.64, I_0 = 0.279).
:func:`fit_jop` fits it to an :class:`ektfoam.EKT` curve on a range of I by least squares in
relative error and reports the true maximum relative error on a dense logarithmic grid.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, NamedTuple

import numpy as np
import numpy.typing as npt

from . import checks
from .theory import FloatOrArray, _as_float_array, _scalar_out

if TYPE_CHECKING:  # pragma: no cover
    from .model import EKT

__all__ = ["JopForterrePouliquen", "JopFit", "DegenerateFitWarning", "fit_jop", "check_I_range"]


def _positive_finite(name: str, value: object) -> float:
    return checks.positive(name, value, what="finite, > 0")


def check_I_range(I_min: object, I_max: object) -> tuple[float, float]:
    """Validate an inertial-number range: finite, ``0 < I_min < I_max``.

    Parameters
    ----------
    I_min, I_max : float
        Range ends [-].

    Returns
    -------
    tuple of float
        ``(I_min, I_max)``.

    Raises
    ------
    ValueError
        Not real numbers, not finite, not positive, or ``I_min >= I_max``.

    Examples
    --------
    >>> check_I_range(1e-4, 1)
    (0.0001, 1.0)
    """
    lo = _positive_finite("I_min", I_min)
    hi = _positive_finite("I_max", I_max)
    if not lo < hi:
        raise ValueError(f"I_max = {hi!r} must be > I_min = {lo!r}")
    return lo, hi


class JopForterrePouliquen:
    r"""The mu(I) law of Jop, Forterre & Pouliquen (2006).

    .. math::

        \mu(I) = \mu_s + \frac{\mu_2 - \mu_s}{1 + I_0 / I}
               = \mu_s + (\mu_2 - \mu_s) \frac{I}{I_0 + I}

    Parameters
    ----------
    mu_s : float
        Static friction coefficient [-], > 0 (``mu(0)``).
    mu_2 : float
        Limiting friction coefficient [-], > mu_s (``mu(inf)``).
    I_0 : float
        Inertial number of the transition [-], > 0.

    Raises
    ------
    ValueError
        A parameter not a real number, not finite, or outside its range.

    References
    ----------
    Jop, Forterre & Pouliquen (2006), Nature 441, 727, doi:10.1038/nature04801.

    Examples
    --------
    Half-way between mu_s and mu_2 at I = I_0:

    >>> law = JopForterrePouliquen(0.38, 0.64, 0.279)
    >>> bool(abs(law.mu(0.279) - 0.51) < 1e-15), float(law.mu(0.0))
    (True, 0.38)
    """

    def __init__(self, mu_s: float, mu_2: float, I_0: float) -> None:
        self.mu_s = _positive_finite("mu_s", mu_s)
        self.mu_2 = _positive_finite("mu_2", mu_2)
        self.I_0 = _positive_finite("I_0", I_0)
        if not self.mu_2 > self.mu_s:
            raise ValueError(f"mu_2 = {self.mu_2!r} must be > mu_s = {self.mu_s!r}")

    @property
    def mu_inf(self) -> float:
        """The limit of mu as I -> inf [-] (= mu_2; the name every mu(I) curve here shares)."""
        return self.mu_2

    def __repr__(self) -> str:
        return f"JopForterrePouliquen(mu_s={self.mu_s!r}, mu_2={self.mu_2!r}, I_0={self.I_0!r})"

    def _I(self, I: npt.ArrayLike) -> npt.NDArray[np.float64]:
        Ia = _as_float_array("I", I)
        if (Ia < 0).any():
            raise ValueError(f"I = {float(Ia[Ia < 0].flat[0])!r} is outside the legal range [0, inf] (inertial number)")
        return Ia

    def mu(self, I: npt.ArrayLike) -> FloatOrArray:
        """Friction coefficient mu(I) [-] (I in [0, inf]; 0 gives mu_s, inf gives mu_2)."""
        Ia = self._I(I)
        with np.errstate(divide="ignore", invalid="ignore"):
            frac = np.where(np.isinf(Ia), 1.0, Ia / (self.I_0 + Ia))
        return _scalar_out(self.mu_s + (self.mu_2 - self.mu_s) * frac)

    def dmu_dlnI(self, I: npt.ArrayLike) -> FloatOrArray:
        r"""Exact d mu / d ln I = (mu_2 - mu_s) I I_0 / (I_0 + I)^2 [-]."""
        Ia = self._I(I)
        with np.errstate(invalid="ignore", over="ignore"):
            t = np.where(np.isinf(Ia), 0.0, Ia / (self.I_0 + Ia))
        return _scalar_out((self.mu_2 - self.mu_s) * t * (1.0 - t))


class DegenerateFitWarning(UserWarning):
    """:func:`fit_jop` ran away to a straight line (I_0 or mu_2 without bound)."""


#: a fit with I_0 above this multiple of I_max, or mu_2 above this multiple of mu_s, is degenerate
DEGENERATE_FACTOR = 100.0


class JopFit(NamedTuple):
    """Result of :func:`fit_jop`: the fitted law and its honest error."""

    #: fitted static friction [-]
    mu_s: float
    #: fitted limiting friction [-]
    mu_2: float
    #: fitted transition inertial number [-]
    I_0: float
    #: max |mu_JFP/mu_EKT - 1| over [I_min, I_max] on the check grid [-]
    max_rel_error: float
    #: fitted range [-]
    I_min: float
    I_max: float
    #: I where the max error occurs [-]
    I_at_max: float
    #: the optimum ran away (I_0 > 100 I_max or mu_2 > 100 mu_s): only the slope
    #: (mu_2 - mu_s)/I_0 is determined, the constants themselves mean nothing
    degenerate: bool = False

    def law(self) -> JopForterrePouliquen:
        """The fitted law as a :class:`JopForterrePouliquen`."""
        return JopForterrePouliquen(self.mu_s, self.mu_2, self.I_0)


def fit_jop(curve: EKT, I_min: float, I_max: float, *, n_fit: int = 400, n_check: int = 20001) -> JopFit:
    r"""Fit the Jop-Forterre-Pouliquen law to ``curve.mu`` on [I_min, I_max].

    Least squares (``scipy.optimize.least_squares``) of the relative residuals
    ``mu_JFP(I_k)/mu(I_k) - 1`` on ``n_fit`` log-spaced points, with the parameters
    ``(ln mu_s, ln(mu_2 - mu_s), ln I_0)`` so that mu_2 > mu_s > 0 and I_0 > 0 always hold;
    several starting points, the best kept. The reported ``max_rel_error`` is then measured
    on ``n_check`` log-spaced points including both ends (not the fit residual).

    Parameters
    ----------
    curve : EKT
        Any object with a vectorised ``mu(I)`` (an :class:`ektfoam.EKT`).
    I_min, I_max : float
        Fitted range [-], finite, 0 < I_min < I_max.
    n_fit, n_check : int
        Points of the fit and of the error check (>= 10 and >= 100).

    Returns
    -------
    JopFit
        ``(mu_s, mu_2, I_0, max_rel_error, I_min, I_max, I_at_max)``.

    Raises
    ------
    ValueError
        Bad range or point counts.

    Warns
    -----
    DegenerateFitWarning
        Where the curve is convex in I over the whole range (EKT at low I: mu - mu_s ~ I^2)
        the least-squares optimum runs off to I_0 -> inf, mu_2 -> inf with (mu_2 - mu_s)/I_0
        fixed: a straight line. The result then has ``degenerate`` True (I_0 > 100 I_max or
        mu_2 > 100 mu_s) and the warning names the slope and a narrower or wider range.

    References
    ----------
    Jop, Forterre & Pouliquen (2006), doi:10.1038/nature04801; Berzi & Vescovi (2015),
    doi:10.1063/1.4905461 (the curve).

    Examples
    --------
    >>> from ektfoam import EKT
    >>> fit = fit_jop(EKT(0.7, 0.5), 1e-3, 5.0)
    >>> fit.degenerate, fit.max_rel_error < 0.1
    (False, True)
    """
    from scipy.optimize import least_squares

    checks.provides("curve", curve, ("mu",), "a mu(I) curve, e.g. ektfoam.EKT(e_n, mu_p)")
    lo, hi = check_I_range(I_min, I_max)
    n_fit = checks.integer("n_fit", n_fit, 10)
    n_check = checks.integer("n_check", n_check, 100)
    I_fit = np.geomspace(lo, hi, int(n_fit))
    target = np.asarray(curve.mu(I_fit), dtype=float)

    def model(p: npt.NDArray[np.float64], I: npt.NDArray[np.float64]) -> npt.NDArray[np.float64]:
        ms, dm, i0 = np.exp(p)
        return ms + dm * I / (i0 + I)

    def resid(p: npt.NDArray[np.float64]) -> npt.NDArray[np.float64]:
        return model(p, I_fit) / target - 1.0

    mu_lo, mu_hi = float(target[0]), float(target[-1])
    span = max(mu_hi - mu_lo, 1e-3 * mu_lo)
    best = None
    for i0 in (math.sqrt(lo * hi), lo * 10.0, hi / 10.0, 0.3):
        for top in (mu_hi + span, mu_hi + 0.1 * span):
            p0 = np.log([max(mu_lo * 0.999, 1e-12), max(top - mu_lo, 1e-12), max(i0, 1e-300)])
            try:
                res = least_squares(resid, p0, method="lm", xtol=1e-15, ftol=1e-15, gtol=1e-15, max_nfev=4000)
            except (ValueError, FloatingPointError):
                continue
            if np.all(np.isfinite(res.x)) and (best is None or res.cost < best.cost):
                best = res
    if best is None:  # pragma: no cover - the starts above always give a finite fit
        raise RuntimeError("fit_jop: no start converged")
    ms, dm, i0 = (float(v) for v in np.exp(best.x))
    I_chk = np.geomspace(lo, hi, int(n_check))
    I_chk[0], I_chk[-1] = lo, hi
    err = np.abs(model(best.x, I_chk) / np.asarray(curve.mu(I_chk), dtype=float) - 1.0)
    k = int(np.argmax(err))
    degenerate = bool(i0 > DEGENERATE_FACTOR * hi or ms + dm > DEGENERATE_FACTOR * ms)
    if degenerate:
        import warnings

        warnings.warn(
            f"fit_jop on [{lo:.3g}, {hi:.3g}] degenerated to a straight line: mu_2 = {ms + dm:.3g}, "
            f"I_0 = {i0:.3g} (only the slope (mu_2 - mu_s)/I_0 = {dm / i0:.4g} is determined; the curve "
            "is convex in I over the range). Fit a range that reaches the curve's inflection "
            "(higher I_max) or use law EKTtable",
            DegenerateFitWarning,
            stacklevel=2,
        )
    return JopFit(ms, ms + dm, i0, float(err[k]), lo, hi, float(I_chk[k]), degenerate)
