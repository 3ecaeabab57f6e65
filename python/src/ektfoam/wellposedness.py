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
from typing import TYPE_CHECKING, Any, NamedTuple, Sequence

import numpy as np
import numpy.typing as npt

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
    m = np.asarray(mu, dtype=float)
    nn = np.asarray(n, dtype=float)
    return _scalar_out(np.asarray(4.0 * nn * nn - 4.0 * nn + m * m * (1.0 - 0.5 * nn) ** 2))


def _wp_from(mu: npt.ArrayLike, dmu: npt.ArrayLike) -> WellPosedness:
    m = np.asarray(mu, dtype=float)
    d = np.asarray(dmu, dtype=float)
    with np.errstate(divide="ignore", invalid="ignore"):
        n = np.where(m > 0.0, d / m, 0.0)
    return WellPosedness(criterion(m, n), _scalar_out(np.asarray(n)))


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
    if hasattr(curve, "evaluate"):
        st = curve.evaluate(I, side=side)
        return _wp_from(st.mu, st.dmu_dlnI)
    return _wp_from(curve.mu(I), curve.dmu_dlnI(I))


def _C_at(curve: Any, I: float, side: str) -> float:
    return float(well_posedness(curve, I, side=side).C)


def _bands_on(curve: Any, a: float, b: float, side_a: str, side_b: str, per_decade: int) -> list[tuple[float, float]]:
    """Intervals of [a, b] (C smooth inside) where C > 0; roots refined by brentq in ln I."""
    from scipy.optimize import brentq

    n = max(64, int(math.ceil(per_decade * math.log10(b / a))) + 1)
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
    curve: "EKT", I_min: float = 1e-12, I_max: float | None = None, *, per_decade: int = 64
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
    lo, hi = check_I_range(I_min, curve.I_dense if I_max is None else I_max)
    if isinstance(per_decade, bool) or not isinstance(per_decade, (int, np.integer)) or per_decade < 4:
        raise ValueError(f"per_decade = {per_decade!r} must be an integer >= 4")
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

    def __init__(self, model: "EKT", I_join: float | None = None, *, alpha: float | None = None) -> None:
        self.model = model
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


_DEFAULTS: "weakref.WeakKeyDictionary[Any, RegularisedEKT]" = weakref.WeakKeyDictionary()


def regularisation(model: "EKT", I_join: float | None = None, *, alpha: float | None = None) -> RegularisedEKT:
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
    if I_join is not None or alpha is not None:
        return RegularisedEKT(model, I_join, alpha=alpha)
    reg = _DEFAULTS.get(model)
    if reg is None:
        reg = _DEFAULTS[model] = RegularisedEKT(model)
    return reg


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

    rows = []
    for mp in mu_p_values:
        m = EKT(e_n, mp)
        reg = regularisation(m)
        rows.append(
            {
                "mu_p": float(mp), "nu_s": m.nu_s, "mu_s": m.mu_s, "I_neutral": reg.I_neutral,
                "I_freeze": m.I_freeze, "I_join": reg.I_join, "mu_join": reg.mu_join, "alpha": reg.alpha,
                "A": reg.A, "I_below_mu_s": reg.I_below_mu_s, "mu_reg_1e-6": float(reg.mu(1e-6)),
            }
        )
    return rows


def _markdown(rows: list[dict[str, float]]) -> str:
    head = ("| mu_p | nu_s | mu_s | I_N: ill-posed below | I_freeze: ill-posed above | I_join | mu(I_join) "
            "| A | mu_reg < mu_s below I = | mu_reg(1e-6) |")
    lines = [head, "|" + "---|" * 10]
    for r in rows:
        lines.append(
            f"| {r['mu_p']:g} | {r['nu_s']:.4f} | {r['mu_s']:.4f} | {r['I_neutral']:.6e} | {r['I_freeze']:.6f} | "
            f"{r['I_join']:.6e} | {r['mu_join']:.5f} | {r['A']:.4e} | {r['I_below_mu_s']:.3e} | {r['mu_reg_1e-6']:.4f} |"
        )
    return "\n".join(lines)


if __name__ == "__main__":  # pragma: no cover - regenerates the table of docs/wellposedness.md
    import sys

    en = float(sys.argv[1]) if len(sys.argv) > 1 else 0.7
    print(_markdown(bounds_table(en, [0.0, 0.05, 0.1, 0.2, 0.3, 0.5, 0.75, 1.0, 2.0, 3.0])))
