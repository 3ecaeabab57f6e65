"""Linear well-posedness of the incompressible mu(I) equations built on the EKT curve.

Criterion (Barker, Schaeffer, Bohorquez & Gray 2015, J. Fluid Mech. 779, 794-818,
doi:10.1017/jfm.2015.412; in this form Barker & Gray 2017, eq. 3.9): with

.. math::

    n(I) = \\frac{I \\mu'(I)}{\\mu} = \\frac{1}{\\mu}\\frac{d\\mu}{d\\ln I}, \\qquad
    C(I) = 4 n^2 - 4 n + \\mu^2 \\left(1 - \\frac{n}{2}\\right)^2,

the equations are ill-posed where ``C > 0``. Any curve with ``mu(0) > 0`` has ``n -> 0`` and
``C -> mu(0)^2 > 0`` as I -> 0, so it is ill-posed at low I; the EKT curve also has
``n = 0`` (mu = mu_inf constant) for ``I > I_freeze``.

:class:`RegularisedEKT` replaces the low-I part by the branch of Barker & Gray (2017),
J. Fluid Mech. 828, 5-32, doi:10.1017/jfm.2017.428,
``mu = (alpha / ln(A / I))^(1/2)``, here joined to EKT with continuous value *and* slope at
``I_join`` (C1), which fixes ``alpha = mu_j^2/(2 n_j)`` and ``A = I_join exp(1/(2 n_j))``.
The formula and the proof that it is well posed are in ``docs/wellposedness.md``.
"""

from __future__ import annotations

import math
import weakref
from collections.abc import Sequence
from typing import TYPE_CHECKING, Any, NamedTuple

import numpy as np
import numpy.typing as npt

from . import checks
from .laws import check_I_range
from .theory import FloatOrArray, _as_float_array, _real_scalar, _scalar_out

if TYPE_CHECKING:  # pragma: no cover
    from .model import EKT

__all__ = [
    "WellPosedness",
    "criterion",
    "well_posedness",
    "ill_posed_ranges",
    "RegularisedEKT",
    "regularisation",
    "bounds_table",
    "growth_factor",
    "short_wave_growth",
    "second_order_estimate",
]


class WellPosedness(NamedTuple):
    """``C`` (ill-posed where > 0) and ``n = d ln mu / d ln I`` at given I."""

    C: FloatOrArray
    n: FloatOrArray


def criterion(mu: npt.ArrayLike, n: npt.ArrayLike) -> FloatOrArray:
    r"""Barker et al. (2015) well-posedness function.

    .. math::

        C = 4 n^2 - 4 n + \mu^2 \left(1 - \frac{n}{2}\right)^2

    Parameters
    ----------
    mu : array_like
        Friction coefficient [-].
    n : array_like
        ``I mu'(I) / mu`` [-].

    Returns
    -------
    float or ndarray
        C [-]; ill-posed where C > 0.

    References
    ----------
    Barker, Schaeffer, Bohorquez & Gray (2015), doi:10.1017/jfm.2015.412.

    Examples
    --------
    A constant friction (n = 0) is always ill-posed:

    >>> float(criterion(0.4, 0.0))
    0.16000000000000003
    """
    m = checks.array("mu", mu)
    nn = checks.array("n", n)
    return _scalar_out(np.asarray(4.0 * nn * nn - 4.0 * nn + m * m * (1.0 - 0.5 * nn) ** 2))


def _wp_from(mu: npt.ArrayLike, dmu: npt.ArrayLike) -> WellPosedness:
    m = np.asarray(mu, dtype=float)
    d = np.asarray(dmu, dtype=float)
    with np.errstate(divide="ignore", invalid="ignore"):
        n = np.where(m > 0.0, d / m, 0.0)
    return WellPosedness(criterion(m, n), _scalar_out(np.asarray(n)))


#: what a curve argument must be (quoted by the checks)
_CURVE = "a mu(I) curve with mu(I) and dmu_dlnI(I), e.g. ektfoam.EKT(e_n, mu_p)"


def _ekt(name: str, model: object) -> EKT:
    from .model import EKT

    return checks.kind(name, model, EKT, "an ektfoam.EKT(e_n, mu_p)")


def well_posedness(curve: Any, I: npt.ArrayLike, *, side: str = "below") -> WellPosedness:
    """``(C, n)`` of a mu(I) curve at ``I``.

    Parameters
    ----------
    curve : EKT or any object with ``mu(I)`` and ``dmu_dlnI(I)``
        For an :class:`ektfoam.EKT` one inverse solve serves both.
    I : array_like
        Inertial number [-], in [0, inf].
    side : {'below', 'above'}
        EKT only: one-sided limit at I_freeze, where n jumps to 0.

    Returns
    -------
    WellPosedness
        ``(C, n)``.

    References
    ----------
    Barker, Schaeffer, Bohorquez & Gray (2015), doi:10.1017/jfm.2015.412.

    Examples
    --------
    >>> from ektfoam import EKT
    >>> m = EKT(0.7, 0.0)
    >>> float(well_posedness(m, 0.0).C) == m.mu_s**2   # n = 0 at I = 0
    True
    """
    checks.provides("curve", curve, ("mu", "dmu_dlnI"), _CURVE)
    if hasattr(curve, "evaluate"):
        st = curve.evaluate(I, side=side)
        return _wp_from(st.mu, st.dmu_dlnI)
    return _wp_from(curve.mu(I), curve.dmu_dlnI(I))


def _C_at(curve: Any, I: float, side: str) -> float:
    return float(well_posedness(curve, I, side=side).C)


def _bands_on(curve: Any, a: float, b: float, side_a: str, side_b: str, per_decade: int) -> list[tuple[float, float]]:
    """Intervals of [a, b] (C smooth inside) where C > 0; roots refined by brentq in ln I."""
    from scipy.optimize import brentq

    n = max(64, math.ceil(per_decade * math.log10(b / a)) + 1)
    s = np.linspace(math.log(a), math.log(b), n)
    I = np.exp(s)
    I[0], I[-1] = a, b
    C = np.asarray(well_posedness(curve, I).C, dtype=float)
    C[0] = _C_at(curve, a, side_a)
    C[-1] = _C_at(curve, b, side_b)
    pos = C > 0.0

    def g(t: float) -> float:
        return _C_at(curve, math.exp(t), "below")

    def root(k: int) -> float:
        """The sign change between samples k and k + 1."""
        lo, hi = s[k], s[k + 1]
        if (k == 0 and side_a != "below") or (k + 1 == n - 1 and side_b != "below"):
            # an end carries a one-sided value that g cannot reproduce: bisect on the interior
            return math.exp(_bisect_inside(g, lo, hi, bool(pos[k])))
        return math.exp(brentq(g, lo, hi, xtol=1e-15, rtol=8.9e-16, maxiter=200))

    out: list[tuple[float, float]] = []
    start = a if pos[0] else None
    for k in range(n - 1):
        if pos[k] != pos[k + 1]:
            r = root(k)
            if pos[k]:
                out.append((start if start is not None else a, r))
                start = None
            else:
                start = r
    if start is not None:
        out.append((start, b))
    return out


def _bisect_inside(g: Any, lo: float, hi: float, positive_at_lo: bool) -> float:
    """Root of g in (lo, hi) by bisection using only interior evaluations."""
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if mid <= lo or mid >= hi:
            break
        if (g(mid) > 0.0) == positive_at_lo:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def ill_posed_ranges(
    curve: EKT, I_min: float = 1e-12, I_max: float | None = None, *, per_decade: int = 64
) -> list[tuple[float, float]]:
    """Intervals of I in [I_min, I_max] where the EKT curve is ill-posed (C > 0).

    C is sampled on ``per_decade`` log-spaced points per decade (with I_freeze, where C
    jumps, as a break point), and every sign change is refined by Brent's method in ln I to
    ~1e-15 relative. Intervals that touch at I_freeze are merged.

    Parameters
    ----------
    curve : EKT
        The curve.
    I_min : float
        Lower end [-], > 0 (default 1e-12).
    I_max : float, optional
        Upper end [-], > I_min; default ``curve.I_dense`` (end of the dense branch).
    per_decade : int
        Sampling density (an ill-posed band narrower than the sample spacing can be missed).

    Returns
    -------
    list of (float, float)
        Sorted, disjoint ``(lo, hi)`` intervals; ends equal to I_min or I_max mean the band
        continues beyond the range.

    Raises
    ------
    ValueError
        Bad range.

    References
    ----------
    Barker, Schaeffer, Bohorquez & Gray (2015), doi:10.1017/jfm.2015.412.

    Examples
    --------
    >>> from ektfoam import EKT
    >>> m = EKT(0.7, 0.5)
    >>> bands = ill_posed_ranges(m)
    >>> len(bands), bands[0][0], bands[1] == (m.I_freeze, m.I_dense)
    (2, 1e-12, True)
    """
    checks.provides("curve", curve, ("mu", "dmu_dlnI") + (("I_dense",) if I_max is None else ()), _CURVE)
    lo, hi = check_I_range(I_min, curve.I_dense if I_max is None else I_max)
    per_decade = checks.integer("per_decade", per_decade, 4)
    brk = getattr(curve, "I_freeze", None)
    pieces = []
    if brk is not None and lo < brk < hi:
        pieces = [(lo, brk, "below", "below"), (brk, hi, "above", "below")]
    else:
        side = "above" if brk is not None and lo == brk else "below"
        pieces = [(lo, hi, side, "below")]
    out: list[tuple[float, float]] = []
    for a, b, sa, sb in pieces:
        for band in _bands_on(curve, a, b, sa, sb, int(per_decade)):
            if out and out[-1][1] == band[0]:
                out[-1] = (out[-1][0], band[1])
            else:
                out.append(band)
    return out


class RegularisedEKT:
    r"""EKT mu(I) with the low-I branch of Barker & Gray (2017), joined C1 at ``I_join``.

    .. math::

        \mu(I) = \begin{cases}
            \left(\dfrac{\alpha}{\ln(A/I)}\right)^{1/2} & 0 < I < I_j \\
            \mu_{EKT}(I) & I \ge I_j
        \end{cases}, \qquad \mu(0) = 0,

        \alpha = \frac{\mu_j^2}{2 n_j}, \quad A = I_j \exp\left(\frac{1}{2 n_j}\right), \quad
        \mu_j = \mu_{EKT}(I_j), \; n_j = \frac{1}{\mu_j}\frac{d\mu_{EKT}}{d\ln I}(I_j).

    On the branch ``n = mu^2/(2 alpha)``, so ``C/mu^2 = m/alpha^2 - 2/alpha + (1 - m/(4 alpha))^2``
    with ``m = mu^2``: convex in m, ``1 - 2/alpha < 0`` at m = 0 (``alpha < 2`` follows from
    ``C_EKT(I_j) <= 0``) and ``C_EKT(I_j)/mu_j^2 <= 0`` at the join, hence ``C <= 0`` on the whole
    branch. The price: ``mu(0) = 0`` instead of mu_s (no yield), mu < mu_s below
    ``I_below_mu_s = A exp(-alpha/mu_s^2)``. Above I_freeze the EKT curve (n = 0) stays ill-posed.

    Parameters
    ----------
    model : EKT
        The curve to regularise.
    I_join : float, optional
        Join point [-]. Legal: on the well-posed part of the EKT curve,
        ``I_neutral <= I_join <= I_freeze``. Give either ``I_join`` or ``alpha``.
    alpha : float, optional
        Branch constant [-]; the join is then the smallest I >= I_neutral where the EKT curve
        has ``mu^2/(2 n) = alpha``. Default (neither given): ``alpha = 1.9``, the value of
        Barker & Gray (2017), which keeps ``C/mu^2 <= 1 - 2/alpha = -0.053`` as I -> 0 and
        puts the join a few per cent above ``I_neutral``. Legal: ``alpha`` between the EKT
        values at I_freeze and at I_neutral (which is < 2).

    Attributes
    ----------
    I_join, mu_join, n_join, alpha, A, log_A : float
        The join and branch constants (everything the C++ side needs). ``A`` is ``inf`` when it
        overflows (nearly elastic grains, n_j -> 0): evaluate with ``log_A``.
    C_join : float
        ``C_EKT(I_join)`` (<= 0).
    I_neutral : float
        Upper end of the EKT low-I ill-posed band (C_EKT = 0).
    I_below_mu_s : float
        Below it the regularised mu is below the EKT yield ratio mu_s.

    References
    ----------
    Barker & Gray (2017), J. Fluid Mech. 828, 5-32, doi:10.1017/jfm.2017.428;
    Barker et al. (2015), doi:10.1017/jfm.2015.412.

    Examples
    --------
    >>> from ektfoam import EKT
    >>> reg = RegularisedEKT(EKT(0.7, 0.5))
    >>> float(reg.mu(0.0)), round(reg.alpha, 12)
    (0.0, 1.9)
    """

    #: Barker & Gray (2017)'s alpha (their section 6)
    DEFAULT_ALPHA = 1.9

    def __init__(self, model: EKT, I_join: float | None = None, *, alpha: float | None = None) -> None:
        self.model = _ekt("model", model)
        bands = ill_posed_ranges(model, 1e-12, model.I_freeze)
        if not bands or bands[0][0] != 1e-12:  # pragma: no cover - C -> mu_s^2 > 0 as I -> 0
            raise RuntimeError(f"{model!r}: no low-I ill-posed band found (internal error)")
        In = bands[0][1]
        for _ in range(1000):  # the root to rounding, on the well-posed side
            if _C_at(model, In, "below") <= 0.0:
                break
            In = In * (1.0 + 2.0**-50)
        self.I_neutral: float = In
        upper = model.I_freeze if len(bands) == 1 else bands[1][0]
        if I_join is not None and alpha is not None:
            raise ValueError("give I_join or alpha, not both (the C1 join fixes one from the other)")
        if I_join is None:
            a = self.DEFAULT_ALPHA if alpha is None else _real_scalar("alpha", alpha)
            Ij = self._join_for_alpha(a, In, upper)
        else:
            Ij = _real_scalar("I_join", I_join)
            if not (In <= Ij <= upper):
                raise ValueError(
                    f"I_join = {Ij!r} is outside the legal range [{In!r}, {upper!r}]: the join must be "
                    "on the well-posed part of the EKT curve, between the top of the low-I ill-posed band and I_freeze"
                )
            if _C_at(model, Ij, "below") > 0.0:
                raise ValueError(f"I_join = {Ij!r}: the EKT curve is ill-posed there (C > 0); choose a larger I_join")
        st = model.evaluate(Ij, side="below")
        self.I_join: float = Ij
        self.mu_join: float = float(st.mu)
        self.n_join: float = float(st.dmu_dlnI) / self.mu_join
        self.alpha: float = self.mu_join**2 / (2.0 * self.n_join)  # C1: value and slope of EKT at I_join
        self.C_join: float = _C_at(model, Ij, "below")
        self.log_A: float = math.log(Ij) + 1.0 / (2.0 * self.n_join)
        # A itself overflows for nearly elastic grains (n_j -> 0): every formula uses log_A
        self.A: float = math.exp(self.log_A) if self.log_A < 709.0 else math.inf
        self.I_below_mu_s: float = math.exp(self.log_A - self.alpha / model.mu_s**2)

    def _alpha_of(self, I: npt.ArrayLike) -> npt.NDArray[np.float64]:
        st = self.model.evaluate(I, side="below")
        return np.asarray(st.mu) ** 3 / (2.0 * np.asarray(st.dmu_dlnI))

    def _join_for_alpha(self, a: float, lo: float, hi: float) -> float:
        from scipy.optimize import brentq

        a_lo = float(self._alpha_of(lo))
        a_hi = float(self._alpha_of(hi))
        if not (a_hi <= a <= a_lo):
            raise ValueError(
                f"alpha = {a!r} is outside the legal range [{a_hi:.6g}, {a_lo:.6g}] for {self.model!r} "
                "(mu^2/(2 n) of the EKT curve between I_neutral and I_freeze)"
            )
        if a == a_lo:
            return lo
        s = np.linspace(math.log(lo), math.log(hi), 400)
        al = self._alpha_of(np.exp(s))
        al[0], al[-1] = a_lo, a_hi
        k = int(np.flatnonzero(al <= a)[0])  # first crossing
        if k == 0:
            return lo
        t = brentq(lambda t: float(self._alpha_of(math.exp(t))) - a, s[k - 1], s[k], xtol=1e-15, rtol=8.9e-16)
        return math.exp(t)

    def __repr__(self) -> str:
        return f"RegularisedEKT({self.model!r}, I_join={self.I_join!r})"

    def _split(self, I: npt.ArrayLike) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.bool_]]:
        Ia = _as_float_array("I", I)
        if (Ia < 0).any():
            raise ValueError(f"I = {float(Ia[Ia < 0].flat[0])!r} is outside the legal range [0, inf] (inertial number)")
        return Ia, Ia < self.I_join

    def _branch_mu(self, I: npt.NDArray[np.float64]) -> npt.NDArray[np.float64]:
        with np.errstate(divide="ignore"):
            L = self.log_A - np.log(I)  # > 1/(2 n_j) > 0 on the branch; inf at I = 0
        return np.sqrt(self.alpha / L)

    def mu(self, I: npt.ArrayLike) -> FloatOrArray:
        """Regularised friction coefficient [-] (0 at I = 0, EKT for I >= I_join)."""
        Ia, low = self._split(I)
        out = np.empty_like(Ia)
        out[low] = self._branch_mu(Ia[low])
        if (~low).any():
            out[~low] = self.model.mu(Ia[~low])
        return _scalar_out(out)

    def dmu_dlnI(self, I: npt.ArrayLike) -> FloatOrArray:
        """Exact d mu / d ln I of the regularised curve: mu^3/(2 alpha) on the branch [-]."""
        Ia, low = self._split(I)
        out = np.empty_like(Ia)
        m = self._branch_mu(Ia[low])
        out[low] = m**3 / (2.0 * self.alpha)
        if (~low).any():
            out[~low] = self.model.dmu_dlnI(Ia[~low])
        return _scalar_out(out)

    def well_posedness(self, I: npt.ArrayLike) -> WellPosedness:
        """``(C, n)`` of the regularised curve."""
        return _wp_from(self.mu(I), self.dmu_dlnI(I))


_DEFAULTS: weakref.WeakKeyDictionary[Any, RegularisedEKT] = weakref.WeakKeyDictionary()


def regularisation(model: EKT, I_join: float | None = None, *, alpha: float | None = None) -> RegularisedEKT:
    """The C1 Barker-Gray (2017) low-I branch of ``model``; see :class:`RegularisedEKT`.

    Without ``I_join`` or ``alpha``: the default (alpha = 1.9), built once per model and
    cached (it costs a root search of the ill-posed band).

    Examples
    --------
    >>> from ektfoam import EKT
    >>> m = EKT(0.7, 0.5)
    >>> regularisation(m) is regularisation(m)
    True
    """
    model = _ekt("model", model)
    if I_join is not None or alpha is not None:
        return RegularisedEKT(model, I_join, alpha=alpha)
    reg = _DEFAULTS.get(model)
    if reg is None:
        reg = _DEFAULTS[model] = RegularisedEKT(model)
    return reg


# --------------------------------------------------------------------------------------
# Short-wave (frozen-coefficient) growth rate of the linearised equations
# (docs/wellposedness-experiment.md): sigma = nu k^2 lambda(s), > 0 exactly where C > 0
# --------------------------------------------------------------------------------------


def _mu_n(mu: object, n: object) -> tuple[float, float]:
    """The base flow's (mu, n) of the short-wave analysis, checked: 0 <= mu < 1, 0 <= n <= 1."""
    return (
        checks.real("mu", mu, checks.Range(0.0, 1.0, hi_open=True), what="stress ratio of the base flow"),
        checks.real("n", n, checks.Range(0.0, 1.0), what="I mu'/mu of the base flow"),
    )


def growth_factor(mu: float, n: float, s: np.ndarray | float) -> np.ndarray | float:
    """Dimensionless short-wave growth rate ``lambda(s) = sigma / (nu k^2)``.

    .. math::

        \\lambda(s) = -\\frac{n - \\beta s + (1 - n) s^2}{1 - \\beta s}, \\qquad
        \\beta = \\mu \\left(1 - \\frac{n}{2}\\right), \\quad s = \\sin 2\\phi

    Parameters
    ----------
    mu : float
        Stress ratio of the base flow [-], ``0 <= mu < 1``.
    n : float
        ``I mu'(I)/mu`` of the base flow [-], ``0 <= n < 1``.
    s : float or ndarray
        ``sin 2 phi`` [-], in [-1, 1]; ``phi`` is the angle of the wave vector to the flow.

    Examples
    --------
    With ``mu = 0`` and ``n = 1`` (``nu`` independent of the strain rate and of the
    pressure: a Newtonian fluid) every short wave decays at ``nu k^2``:

    >>> float(growth_factor(0.0, 1.0, 0.3))
    -1.0
    """
    mu, n = _mu_n(mu, n)
    beta = mu * (1.0 - 0.5 * n)
    s = checks.array("s", s)
    out = -(n - beta * s + (1.0 - n) * s * s) / (1.0 - beta * s)
    return float(out) if out.ndim == 0 else out


def short_wave_growth(mu: float, n: float) -> tuple[float, float]:
    """The largest short-wave growth factor over orientations: ``(lambda_max, s_max)``.

    ``sigma_max = nu k^2 lambda_max``: positive (short waves grow, at a rate that increases
    without bound with ``k``: ill-posed) exactly where Barker et al. (2015)'s
    ``C = 4 n^2 - 4 n + mu^2 (1 - n/2)^2 > 0``.

    Parameters
    ----------
    mu : float
        Stress ratio [-], in [0, 1).
    n : float
        ``I mu'/mu`` [-], in [0, 1].

    Returns
    -------
    (float, float)
        ``lambda_max`` [-] and the ``s = sin 2 phi`` where it is reached.

    Raises
    ------
    ValueError
        ``mu`` or ``n`` out of range.

    Examples
    --------
    A constant friction (``n = 0``) is ill-posed; for small ``mu`` the maximum is near
    ``mu^2/4`` at ``s = mu/2``:

    >>> lam, s = short_wave_growth(0.01, 0.0)
    >>> round(lam / (0.01**2 / 4), 3), round(s / 0.005, 3)
    (1.0, 1.0)
    """
    from scipy.optimize import minimize_scalar

    mu, n = _mu_n(mu, n)
    s = np.linspace(-1.0, 1.0, 4001)
    lam = np.asarray(growth_factor(mu, n, s))
    k = int(np.argmax(lam))
    lo, hi = s[max(k - 1, 0)], s[min(k + 1, s.size - 1)]
    res = minimize_scalar(
        lambda x: -growth_factor(mu, n, x), bounds=(lo, hi), method="bounded", options={"xatol": 1e-14}
    )
    best = (float(lam[k]), float(s[k]))
    if res.success and -res.fun >= best[0]:
        best = (float(-res.fun), float(res.x))
    return best


def second_order_estimate(mu: float, n: float) -> tuple[float, float, float]:
    r"""Fastest growing wave of a second-order collocated finite-volume scheme (an estimate).

    In the short-wave problem the growth factor ``lambda(s)`` is what is left of a near
    cancellation: the viscous term ``-nu k^2`` against the strain-rate dependence of ``nu``,
    ``+(1 - n) cos^2(2 phi) nu k^2/(1 - beta s)``. On a uniform mesh of spacing ``dy`` the
    first is discretised by the compact Laplacian, symbol ``k_L^2 = 4 sin^2(k dy/2)/dy^2``,
    the second through cell-centre gradients and face interpolation, symbol
    ``k_G^2 = sin^2(k dy)/dy^2 = k_L^2 cos^2(k dy/2)`` (waves along one mesh direction).
    Then

    .. math::

        \sigma \approx \nu k_L^2 \left[\lambda(s) - a(s) \sin^2\frac{k\,dy}{2}\right],
        \qquad a(s) = \frac{(1 - n)(1 - s^2)}{1 - \beta s},

    so the scheme damps every wave with ``sin^2(k dy/2) > lambda/a`` (for the raw EKT state
    of the tutorial: fewer than 17 cells per wavelength) and grows fastest the one at
    ``sin^2(k dy/2) = lambda/(2a)``, where ``sigma dy^2/nu = lambda^2/a``: a fixed number of
    cells per wavelength, so the fastest discrete rate grows as ``1/dy^2``. The pressure coupling, the walls and the
    variation of ``nu`` across the layer are left out: an estimate, to compare with the runs.

    Returns
    -------
    (float, float, float)
        ``k dy`` of the fastest wave, its ``s``, and ``c`` with ``sigma_max ~ c nu / dy^2``
        (``nan`` values when the curve is well posed there).

    Examples
    --------
    >>> kd, s, c = second_order_estimate(0.3895, 0.0065)   # raw EKT at I = 0.0196
    >>> round(2 * math.pi / kd, 1), round(s, 2), round(c * 1e3, 2)
    (24.4, 0.2, 1.12)
    """
    from scipy.optimize import minimize_scalar

    mu, n = _mu_n(mu, n)
    beta = mu * (1.0 - 0.5 * n)

    def best(sv: float) -> float:
        lam = float(growth_factor(mu, n, sv))
        if lam <= 0:
            return 0.0
        a = (1.0 - n) * (1.0 - sv * sv) / (1.0 - beta * sv)
        return lam * lam / a

    lam, s0 = short_wave_growth(mu, n)
    if lam <= 0:
        return float("nan"), float("nan"), float("nan")
    res = minimize_scalar(
        lambda sv: -best(sv),
        bounds=(max(-1.0, s0 - 0.5), min(1.0, s0 + 0.5)),
        method="bounded",
        options={"xatol": 1e-12},
    )
    sv = float(res.x) if -res.fun >= best(s0) else s0
    lam_s = float(growth_factor(mu, n, sv))
    a = (1.0 - n) * (1.0 - sv * sv) / (1.0 - beta * sv)
    q = lam_s / (2.0 * a)
    return 2.0 * math.asin(math.sqrt(min(q, 1.0))), sv, lam_s * lam_s / a


def bounds_table(e_n: float, mu_p_values: Sequence[float]) -> list[dict[str, float]]:
    """Per material: the ill-posed bounds and the default regularisation constants.

    Parameters
    ----------
    e_n : float
        Normal restitution [-].
    mu_p_values : sequence of float
        Interparticle frictions [-].

    Returns
    -------
    list of dict
        Keys ``mu_p, nu_s, mu_s, I_neutral`` (top of the low-I ill-posed band),
        ``I_freeze`` (ill-posed above), ``I_join, mu_join, alpha, A, I_below_mu_s`` and
        ``mu_reg_1e-6`` (regularised mu at I = 1e-6).
    """
    from .model import EKT

    if isinstance(mu_p_values, (str, bytes)) or not isinstance(mu_p_values, Sequence):
        raise checks.InputError(
            f"mu_p_values = {mu_p_values!r} ({type(mu_p_values).__name__}) is not a sequence; "
            "legal: a list of interparticle frictions, e.g. [0.0, 0.5]"
        )
    rows = []
    for mp in mu_p_values:
        m = EKT(e_n, mp)
        reg = regularisation(m)
        rows.append(
            {
                "mu_p": float(mp),
                "nu_s": m.nu_s,
                "mu_s": m.mu_s,
                "I_neutral": reg.I_neutral,
                "I_freeze": m.I_freeze,
                "I_join": reg.I_join,
                "mu_join": reg.mu_join,
                "alpha": reg.alpha,
                "A": reg.A,
                "I_below_mu_s": reg.I_below_mu_s,
                "mu_reg_1e-6": float(reg.mu(1e-6)),
            }
        )
    return rows
