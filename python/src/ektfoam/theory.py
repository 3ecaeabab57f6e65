"""Table I of Berzi & Vescovi (2015): the functions of extended kinetic theory in the dense limit.

Reference: D. Berzi and D. Vescovi, "Different singularities in the functions of extended
kinetic theory at the origin of the yield stress in granular flows", Phys. Fluids 27, 013302
(2015), doi:10.1063/1.4905461. The equations are listed in ``docs/theory.md`` (the single
source); this module is their Python reference implementation.

Units: the paper takes the grain diameter ``d`` and the grain density ``rho_p`` as units, so
every function here is dimensionless (``[-]``): volume fractions, restitution and friction
coefficients, ``f1 = p/(rho_p d^2 ... )`` etc. are all pure numbers. ``L_star`` and the
correlation length are lengths in units of ``d``.

Every function singular at the shear rigidity ``nu_s`` (``g0``, ``f1``, ``f2``, ``f3``) has a
``*_from_gap`` twin that takes the gap ``x = nu_s - nu`` instead of ``nu``: close to ``nu_s``
the volume fraction itself cannot carry the digits (at ``I = 1e-8`` the gap is ~1e-16), the
gap can. The ``nu`` versions form the gap once and call the same kernel.

Domain of validity: the expressions are the *dense-limit* forms, meaningful for
``NU_DENSE = 0.4 < nu < nu_s``. For ``nu < 0.4`` they are continued as they stand (``f = 1``,
Carnahan-Starling ``g0``): finite and smooth, but the streaming (kinetic) stresses that
dominate there are neglected. Inputs outside ``[0, nu_s]`` raise ``ValueError``.
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from . import checks

__all__ = [
    "NU_RCP",
    "NU_FREEZE",
    "NU_DENSE",
    "NU_S_FRICTIONLESS",
    "NU_S_FRICTIONAL",
    "RIGIDITY_DECAY",
    "J",
    "effective_restitution",
    "shear_rigidity",
    "blending",
    "blending_from_gap",
    "radial_distribution",
    "radial_distribution_from_gap",
    "f1",
    "f2",
    "f3",
    "f1_from_gap",
    "f2_from_gap",
    "f3_from_gap",
    "L_star",
    "dissipation_ratio",
    "correlation_coefficient",
    "nuG_coefficients",
    "check_material",
    "conductivity_coefficient",
    "f4",
    "f4_from_gap",
    "correlation_length",
    "volume_fraction_from_f1",
    "volume_fraction_from_pressure",
]

#: Random close packing: the singularity of L* (Table I), independent of friction [-].
NU_RCP = 0.64
#: Freezing point: above it molecular chaos breaks and L > 1 (Eq. 5) [-].
NU_FREEZE = 0.49
#: Start of the dense limit: the blending f of Table I is 1 below it [-].
NU_DENSE = 0.4
#: Shear rigidity of frictionless spheres (Fig. 2 fit at mu_p = 0) [-].
NU_S_FRICTIONLESS = 0.636
#: Shear rigidity of very frictional spheres (Fig. 2 fit, mu_p -> infinity) [-].
NU_S_FRICTIONAL = 0.58
#: Decay rate of the Fig. 2 fit nu_s(mu_p) [-].
RIGIDITY_DECAY = 4.5

FloatOrArray = float | npt.NDArray[np.float64]

_SQRT_PI = float(np.sqrt(np.pi))


# --------------------------------------------------------------------------- validation
def _as_float_array(name: str, value: npt.ArrayLike) -> npt.NDArray[np.float64]:
    """``value`` as a float64 array; booleans, strings, None, complex, objects and NaN are refused."""
    return checks.array(name, value)


def _first_bad(arr: npt.NDArray[np.float64], bad: npt.NDArray[np.bool_]) -> float:
    return float(np.broadcast_to(arr, bad.shape)[bad].flat[0])


def _check_range(
    name: str,
    arr: npt.NDArray[np.float64],
    lo: float,
    hi: float,
    *,
    lo_open: bool = False,
    hi_open: bool = False,
    what: str = "",
) -> None:
    bad = (arr < lo) | (arr > hi) | ((arr == lo) if lo_open else False) | ((arr == hi) if hi_open else False)
    bad = np.asarray(bad)
    if bad.any():
        legal = f"{'(' if lo_open else '['}{lo:g}, {hi:g}{')' if hi_open else ']'}"
        raise ValueError(f"{name} = {_first_bad(arr, bad)!r} is outside the legal range {legal}{what}")


def _real_scalar(name: str, value: object) -> float:
    """A finite-or-infinite real scalar (bool, str, None, NaN refused): :func:`ektfoam.checks.real`."""
    return checks.real(name, value)


def check_material(e_n: object, mu_p: object) -> tuple[float, float, float]:
    """Validate a material and return ``(e_n, mu_p, e)``.

    Parameters
    ----------
    e_n : float
        Normal coefficient of restitution [-], legal range (0, 1].
    mu_p : float
        Interparticle friction coefficient [-], finite and >= 0.

    Returns
    -------
    tuple of float
        ``(e_n, mu_p, e)`` with ``e`` the effective restitution (:func:`effective_restitution`).

    Raises
    ------
    ValueError
        A parameter that is not a real number, is NaN or out of range, or a pair whose
        effective restitution is outside (0, 1). ``e = 1`` (``e_n = 1``, ``mu_p = 0``) is refused
        because ``1 - e^2 = 0`` means no collisional dissipation (``f3 = 0``): there is no steady
        simple shear and ``L*`` is infinite.

    Examples
    --------
    >>> check_material(0.7, 0.0)
    (0.7, 0.0, 0.7)
    """
    en = checks.real("e_n", e_n, checks.Range(0.0, 1.0, lo_open=True), what="normal restitution")
    mp = checks.real("mu_p", mu_p, checks.Range(0.0, np.inf), what="interparticle friction, finite")
    e = float(effective_restitution(en, mp))
    if not e > 0.0:
        raise ValueError(
            f"effective restitution e = e_n - 1.5 mu_p exp(-3 mu_p) = {e:.6g} for e_n = {en!r}, mu_p = {mp!r} "
            "is outside the legal range (0, 1): it needs e_n > 1.5 mu_p exp(-3 mu_p) "
            "(for every mu_p: e_n > 0.184, the minimum being at mu_p = 1/3)"
        )
    if not e < 1.0:
        raise ValueError(
            f"effective restitution e = {e!r} for e_n = {en!r}, mu_p = {mp!r} is outside the legal range (0, 1): "
            "e = 1 means elastic, frictionless grains, 1 - e^2 = 0, no collisional dissipation (f3 = 0) and "
            "no steady simple shear; use e_n < 1 or mu_p > 0"
        )
    return en, mp, e


def _material_arrays(
    e_n: npt.ArrayLike, mu_p: npt.ArrayLike
) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64], npt.NDArray[np.float64]]:
    """Vectorised material check: ``e_n`` in (0, 1], ``mu_p`` >= 0 finite, 0 < e < 1."""
    en = _as_float_array("e_n", e_n)
    mp = _as_float_array("mu_p", mu_p)
    _check_range("e_n", en, 0.0, 1.0, lo_open=True, what=" (normal restitution)")
    _check_range("mu_p", mp, 0.0, np.inf, hi_open=True, what=" (interparticle friction, finite)")
    e = _effective_restitution(en, mp)
    bad = np.asarray((e <= 0.0) | (e >= 1.0))
    if bad.any():
        en_b = _first_bad(en, bad)
        mp_b = _first_bad(mp, bad)
        e_b = _first_bad(e, bad)
        raise ValueError(
            f"effective restitution e = e_n - 1.5 mu_p exp(-3 mu_p) = {e_b:.6g} for e_n = {en_b!r}, "
            f"mu_p = {mp_b!r} is outside the legal range (0, 1)"
            + (" (e = 1: no collisional dissipation, 1 - e^2 = 0)" if e_b >= 1.0 else "")
        )
    return en, mp, e


def _effective_restitution(en: npt.NDArray[np.float64], mp: npt.NDArray[np.float64]) -> npt.NDArray[np.float64]:
    """e = e_n - 1.5 mu_p exp(-3 mu_p) (Table I): the one place the formula is written."""
    return en - 1.5 * mp * np.exp(-3.0 * mp)


def correlation_coefficient(e: npt.ArrayLike) -> FloatOrArray:
    r"""Coefficient ``a = 26 (1 - e)/15`` of the bracket of L* (Table I).

    The bracket ``B = 1 + a (nu - 0.49)/(0.64 - nu)`` is what both :func:`L_star` and the local
    model (:class:`ektfoam.EKT`, where ``L = B`` in simple shear) are built from.

    Parameters
    ----------
    e : array_like
        Effective restitution [-] (:func:`effective_restitution`).

    Returns
    -------
    float or ndarray
        a [-].

    Examples
    --------
    >>> float(correlation_coefficient(0.7)) == 26 * 0.3 / 15
    True
    """
    ea = _as_float_array("e", e)
    return _scalar_out(26.0 * (1.0 - ea) / 15.0)


def _scalar_out(arr: npt.NDArray[np.float64]) -> FloatOrArray:
    return arr[()] if arr.ndim == 0 else arr


# --------------------------------------------------------------------------- material constants
def J(e_n: npt.ArrayLike) -> FloatOrArray:
    r"""Coefficient J of the shear viscosity (Table I).

    .. math::

        J = \frac{1 + e_n}{2} + \frac{\pi}{4}
            \frac{(3 e_n - 1)(1 + e_n)^2}{24 - (1 - e_n)(11 - e_n)}

    Parameters
    ----------
    e_n : array_like
        Normal coefficient of restitution [-], in (0, 1].

    Returns
    -------
    float or ndarray
        J [-].

    References
    ----------
    Berzi & Vescovi (2015), Phys. Fluids 27, 013302, Table I, doi:10.1063/1.4905461.

    Examples
    --------
    Elastic grains: ``J = 1 + (pi/4) 2 * 4 / 24 = 1 + pi/12``.

    >>> import math
    >>> bool(abs(J(1.0) - (1 + math.pi / 12)) < 1e-15)
    True
    """
    en = _as_float_array("e_n", e_n)
    _check_range("e_n", en, 0.0, 1.0, lo_open=True, what=" (normal restitution)")
    out = (1.0 + en) / 2.0 + (np.pi / 4.0) * (3.0 * en - 1.0) * (1.0 + en) ** 2 / (24.0 - (1.0 - en) * (11.0 - en))
    return _scalar_out(out)


def effective_restitution(e_n: npt.ArrayLike, mu_p: npt.ArrayLike) -> FloatOrArray:
    r"""Effective coefficient of restitution of frictional spheres with e_t = 1 (Table I).

    .. math::

        e = e_n - \frac{3}{2} \mu_p \exp(-3 \mu_p)

    The model needs ``0 < e < 1`` (see :func:`check_material`); this function returns the bare
    formula, which is negative for ``e_n < 0.184`` near ``mu_p = 1/3`` (its minimum).

    Parameters
    ----------
    e_n : array_like
        Normal coefficient of restitution [-], in (0, 1].
    mu_p : array_like
        Interparticle friction coefficient [-], finite, >= 0.

    Returns
    -------
    float or ndarray
        e [-].

    References
    ----------
    Berzi & Vescovi (2015), Table I, doi:10.1063/1.4905461 (after Chialvo & Sundaresan 2013).

    Examples
    --------
    >>> float(effective_restitution(0.7, 0.0))
    0.7
    """
    en = _as_float_array("e_n", e_n)
    mp = _as_float_array("mu_p", mu_p)
    _check_range("e_n", en, 0.0, 1.0, lo_open=True, what=" (normal restitution)")
    _check_range("mu_p", mp, 0.0, np.inf, hi_open=True, what=" (interparticle friction, finite)")
    return _scalar_out(_effective_restitution(en, mp))


def shear_rigidity(mu_p: npt.ArrayLike) -> FloatOrArray:
    r"""Volume fraction at shear rigidity, fit of Fig. 2 to Chialvo, Sun & Sundaresan (2012).

    .. math::

        \nu_s = 0.58 + (0.636 - 0.58) \exp(-4.5 \mu_p)

    Parameters
    ----------
    mu_p : array_like
        Interparticle friction coefficient [-], finite, >= 0.

    Returns
    -------
    float or ndarray
        nu_s [-], in (0.58, 0.636].

    References
    ----------
    Berzi & Vescovi (2015), Fig. 2, doi:10.1063/1.4905461.

    Examples
    --------
    >>> float(shear_rigidity(0.0))
    0.636
    """
    mp = _as_float_array("mu_p", mu_p)
    _check_range("mu_p", mp, 0.0, np.inf, hi_open=True, what=" (interparticle friction, finite)")
    return _scalar_out(NU_S_FRICTIONAL + (NU_S_FRICTIONLESS - NU_S_FRICTIONAL) * np.exp(-RIGIDITY_DECAY * mp))


def dissipation_ratio(e_n: npt.ArrayLike, mu_p: npt.ArrayLike) -> FloatOrArray:
    r"""Ratio R = f3/f2 of Table I, independent of the volume fraction.

    .. math::

        R = \frac{f_3}{f_2} = \frac{15 (1 - e^2)}{2 J}

    Parameters
    ----------
    e_n : array_like
        Normal coefficient of restitution [-], in (0, 1].
    mu_p : array_like
        Interparticle friction [-], >= 0, with 0 < e < 1.

    Returns
    -------
    float or ndarray
        R [-].

    References
    ----------
    Berzi & Vescovi (2015), Table I and Eq. 6, doi:10.1063/1.4905461.

    Examples
    --------
    >>> float(dissipation_ratio(0.7, 0.0)) == 15 * (1 - 0.7**2) / (2 * float(J(0.7)))
    True
    """
    en, _mp, e = _material_arrays(e_n, mu_p)
    return _scalar_out(15.0 * (1.0 - e * e) / (2.0 * np.asarray(J(en))))


# --------------------------------------------------------------------------- gap kernels (no checks)
def _blend_gap(
    x: npt.NDArray[np.float64], nu_s: npt.NDArray[np.float64] | float
) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64], npt.NDArray[np.float64]]:
    """Blending ``f``, ``1 - f`` and ``df/dnu`` from the gap ``x = nu_s - nu`` (docs/theory.md).

    With ``D = nu_s - 0.4``: ``f = x (2 D - x)/D^2`` (accurate as x -> 0) and
    ``1 - f = ((D - x)/D)^2`` (accurate as nu -> 0.4) for ``nu >= 0.4``; ``f = 1`` below.
    """
    D = nu_s - NU_DENSE
    dense = x <= D  # nu >= 0.4
    f = np.where(dense, x * (2.0 * D - x) / (D * D), 1.0)
    omf = np.where(dense, ((D - x) / D) ** 2, 0.0)
    dfdnu = np.where(dense, -2.0 * (D - x) / (D * D), 0.0)
    return f, omf, dfdnu


def _carnahan_starling(nu: npt.NDArray[np.float64]) -> npt.NDArray[np.float64]:
    """Carnahan-Starling ``(2 - nu)/(2 (1 - nu)^3)``: the dilute part of g0."""
    return (2.0 - nu) / (2.0 * (1.0 - nu) ** 3)


def _carnahan_starling_slope(nu: npt.NDArray[np.float64], cs: npt.NDArray[np.float64]) -> npt.NDArray[np.float64]:
    """d/dnu of :func:`_carnahan_starling`, given its value ``cs``."""
    return cs * (3.0 / (1.0 - nu) - 1.0 / (2.0 - nu))


def _xg0_and_slope(
    x: npt.NDArray[np.float64], nu_s: npt.NDArray[np.float64] | float
) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]:
    """``N = x g0`` and ``x g0'(nu)/g0`` from the gap, with no 1/x anywhere (x may be 0).

    ``ln g0 = ln N - ln x``; the slope is what the inverse mappings (I -> nu in the local
    model, p/T -> nu in the non-local one) need for Newton.
    """
    nu = nu_s - x
    f, omf, fp = _blend_gap(x, nu_s)
    cs = _carnahan_starling(nu)
    csp = _carnahan_starling_slope(nu, cs)
    N = 2.0 * omf + x * f * cs
    xg = (2.0 * omf + x * x * f * csp + x * fp * (x * cs - 2.0)) / N
    return N, xg


def _g0_gap(x: npt.NDArray[np.float64], nu_s: npt.NDArray[np.float64] | float) -> npt.NDArray[np.float64]:
    nu = nu_s - x
    f, omf, _ = _blend_gap(x, nu_s)
    with np.errstate(divide="ignore", invalid="ignore"):
        sing = np.where(omf > 0.0, omf * 2.0 / x, 0.0)
    return f * _carnahan_starling(nu) + sing


# --------------------------------------------------------------------------- Table I functions
def _nu_and_gap(nu: npt.ArrayLike, nu_s: npt.ArrayLike) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]:
    nua = _as_float_array("nu", nu)
    nus = _as_float_array("nu_s", nu_s)
    _check_range("nu_s", nus, NU_DENSE, NU_RCP, lo_open=True, hi_open=True, what=" (shear rigidity)")
    bad = np.asarray((nua < 0.0) | (nua > nus))
    if bad.any():
        raise ValueError(
            f"nu = {_first_bad(nua, bad)!r} is outside the legal range [0, nu_s] (nu_s = {_first_bad(nus, bad)!r})"
        )
    return nua, nus


def _gap_and_nus(gap: npt.ArrayLike, nu_s: npt.ArrayLike) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]:
    xa = _as_float_array("gap", gap)
    nus = _as_float_array("nu_s", nu_s)
    _check_range("nu_s", nus, NU_DENSE, NU_RCP, lo_open=True, hi_open=True, what=" (shear rigidity)")
    bad = np.asarray((xa < 0.0) | (xa > nus))
    if bad.any():
        raise ValueError(
            f"gap = {_first_bad(xa, bad)!r} is outside the legal range [0, nu_s] "
            f"(nu_s = {_first_bad(nus, bad)!r}); gap = nu_s - nu"
        )
    return xa, nus


def blending(nu: npt.ArrayLike, nu_s: npt.ArrayLike) -> FloatOrArray:
    r"""Blending function f of the radial distribution function (Table I).

    .. math::

        f = \begin{cases} 1 & \nu < 0.4 \\
            \dfrac{\nu^2 - 0.8 \nu + \nu_s (0.8 - \nu_s)}{0.8 \nu_s - 0.16 - \nu_s^2}
            = \dfrac{(\nu_s - \nu)(\nu + \nu_s - 0.8)}{(\nu_s - 0.4)^2} & \nu \ge 0.4
            \end{cases}

    ``f(0.4) = 1``, ``f'(0.4) = 0``, ``f(nu_s) = 0``.

    Parameters
    ----------
    nu : array_like
        Volume fraction [-], in [0, nu_s].
    nu_s : array_like
        Shear rigidity [-], in (0.4, 0.64).

    Returns
    -------
    float or ndarray
        f [-], in [0, 1].

    References
    ----------
    Berzi & Vescovi (2015), Table I, doi:10.1063/1.4905461; Vescovi et al. (2013).

    Examples
    --------
    >>> float(blending(0.4, 0.6)), float(blending(0.6, 0.6))
    (1.0, 0.0)
    """
    nua, nus = _nu_and_gap(nu, nu_s)
    return _scalar_out(_blend_gap(nus - nua, nus)[0])


def blending_from_gap(gap: npt.ArrayLike, nu_s: npt.ArrayLike) -> FloatOrArray:
    r"""Blending function f of :func:`blending` evaluated from the gap ``x = nu_s - nu``.

    .. math::

        f = \frac{x (2 D - x)}{D^2}, \quad D = \nu_s - 0.4 \quad (x \le D); \qquad f = 1 \quad (x > D)

    Parameters
    ----------
    gap : array_like
        ``nu_s - nu`` [-], in [0, nu_s].
    nu_s : array_like
        Shear rigidity [-], in (0.4, 0.64).

    Returns
    -------
    float or ndarray
        f [-].

    References
    ----------
    Berzi & Vescovi (2015), Table I, doi:10.1063/1.4905461.

    Examples
    --------
    ``f ~ 2 x / D`` as the gap vanishes:

    >>> bool(abs(blending_from_gap(1e-20, 0.6) / (2e-20 / 0.2) - 1) < 1e-15)
    True
    """
    xa, nus = _gap_and_nus(gap, nu_s)
    return _scalar_out(_blend_gap(xa, nus)[0])


def radial_distribution(nu: npt.ArrayLike, nu_s: npt.ArrayLike) -> FloatOrArray:
    r"""Radial distribution function at contact g0 of Vescovi et al. (2013) with nu_s (Table I).

    .. math::

        g_0 = f \frac{2 - \nu}{2 (1 - \nu)^3} + (1 - f) \frac{2}{\nu_s - \nu}

    Singular at ``nu = nu_s`` (returns ``inf`` there). Close to ``nu_s`` use
    :func:`radial_distribution_from_gap`.

    Parameters
    ----------
    nu : array_like
        Volume fraction [-], in [0, nu_s].
    nu_s : array_like
        Shear rigidity [-], in (0.4, 0.64).

    Returns
    -------
    float or ndarray
        g0 [-], >= 1.

    References
    ----------
    Berzi & Vescovi (2015), Table I, doi:10.1063/1.4905461.

    Examples
    --------
    Below 0.4 it is Carnahan-Starling, 1 at nu = 0:

    >>> float(radial_distribution(0.0, 0.6))
    1.0
    """
    nua, nus = _nu_and_gap(nu, nu_s)
    return _scalar_out(_g0_gap(nus - nua, nus))


def radial_distribution_from_gap(gap: npt.ArrayLike, nu_s: npt.ArrayLike) -> FloatOrArray:
    r"""Radial distribution function g0 of :func:`radial_distribution` from the gap ``x = nu_s - nu``.

    .. math::

        g_0 = f(x) \frac{2 - \nu}{2 (1 - \nu)^3} + \left(\frac{D - x}{D}\right)^2 \frac{2}{x},
        \qquad \nu = \nu_s - x, \; D = \nu_s - 0.4

    Parameters
    ----------
    gap : array_like
        ``nu_s - nu`` [-], in [0, nu_s]; ``inf`` is returned at 0.
    nu_s : array_like
        Shear rigidity [-], in (0.4, 0.64).

    Returns
    -------
    float or ndarray
        g0 [-].

    References
    ----------
    Berzi & Vescovi (2015), Table I, doi:10.1063/1.4905461.

    Examples
    --------
    ``g0 ~ 2/x`` as x -> 0:

    >>> bool(abs(radial_distribution_from_gap(1e-30, 0.6) * 1e-30 / 2 - 1) < 1e-15)
    True
    """
    xa, nus = _gap_and_nus(gap, nu_s)
    return _scalar_out(_g0_gap(xa, nus))


def nuG_coefficients(
    e_n: npt.ArrayLike, mu_p: npt.ArrayLike
) -> tuple[FloatOrArray, FloatOrArray, FloatOrArray, FloatOrArray]:
    r"""The constants ``c_i`` of ``f_i = c_i nu G`` (i = 1..4): every dense-limit function is ``nu G`` times one.

    .. math::

        c_1 = 2 (1 + e_n), \quad c_2 = rac{8 J}{5 \sqrt{\pi}}, \quad
        c_3 = rac{12}{\sqrt{\pi}} (1 - e^2), \quad c_4 = rac{4}{\sqrt{\pi}} M_\infty(e_n)

    This is the one place the prefactors are written: :func:`f1` ... :func:`f4`, the local
    model (``K = c2/c1``, ``R = c3/c2``) and the non-local solver all take them from here.

    Parameters
    ----------
    e_n, mu_p : array_like
        Material (see :func:`check_material`).

    Returns
    -------
    tuple
        ``(c1, c2, c3, c4)`` [-].

    Examples
    --------
    >>> c1, c2, c3, c4 = nuG_coefficients(0.7, 0.0)
    >>> bool(abs(c3 / c2 - dissipation_ratio(0.7, 0.0)) < 1e-15)
    True
    """
    en, _mp, e = _material_arrays(e_n, mu_p)
    c1 = 2.0 * (1.0 + en)
    c2 = 8.0 * np.asarray(J(en)) / (5.0 * _SQRT_PI)
    c3 = 12.0 / _SQRT_PI * (1.0 - e * e)
    c4 = 4.0 / _SQRT_PI * np.asarray(conductivity_coefficient(en))
    return _scalar_out(c1), _scalar_out(c2), _scalar_out(c3), _scalar_out(c4)


def _f_common(
    x: npt.NDArray[np.float64], nus: npt.NDArray[np.float64], nu: npt.NDArray[np.float64] | None = None
) -> npt.NDArray[np.float64]:
    """``nu G = nu^2 g0`` from the gap (and nu itself when the caller has it: exact as nu -> 0)."""
    nu = nus - x if nu is None else nu
    return nu * nu * _g0_gap(x, nus)


def f1_from_gap(gap: npt.ArrayLike, e_n: npt.ArrayLike, mu_p: npt.ArrayLike) -> FloatOrArray:
    r"""f1 = p/T of Table I from the gap ``x = nu_s(mu_p) - nu``; see :func:`f1`.

    .. math::

        f_1 = 2 (1 + e_n) \nu G, \quad G = \nu g_0(x), \quad \nu = \nu_s - x

    Parameters
    ----------
    gap : array_like
        ``nu_s - nu`` [-], in [0, nu_s].
    e_n : array_like
        Normal restitution [-], in (0, 1].
    mu_p : array_like
        Interparticle friction [-], >= 0 (with 0 < e < 1).

    Returns
    -------
    float or ndarray
        f1 [-] (pressure in units of rho_p T).

    References
    ----------
    Berzi & Vescovi (2015), Table I, doi:10.1063/1.4905461.

    Examples
    --------
    >>> float(f1_from_gap(0.636, 0.7, 0.0))  # nu = 0
    0.0
    """
    en, mp, _ = _material_arrays(e_n, mu_p)
    xa, nus = _gap_and_nus(gap, shear_rigidity(mp))
    with np.errstate(over="ignore"):
        return _scalar_out(nuG_coefficients(en, mp)[0] * _f_common(xa, nus))


def f2_from_gap(gap: npt.ArrayLike, e_n: npt.ArrayLike, mu_p: npt.ArrayLike) -> FloatOrArray:
    r"""f2 = s/(T^1/2 gammaDot) of Table I from the gap ``x = nu_s(mu_p) - nu``; see :func:`f2`.

    .. math::

        f_2 = \frac{8 J}{5 \sqrt{\pi}} \nu G, \quad \nu = \nu_s - x

    Parameters
    ----------
    gap : array_like
        ``nu_s - nu`` [-], in [0, nu_s].
    e_n : array_like
        Normal restitution [-], in (0, 1].
    mu_p : array_like
        Interparticle friction [-], >= 0 (with 0 < e < 1).

    Returns
    -------
    float or ndarray
        f2 [-].

    References
    ----------
    Berzi & Vescovi (2015), Table I, doi:10.1063/1.4905461.

    Examples
    --------
    >>> float(f2_from_gap(0.636, 0.7, 0.0))
    0.0
    """
    en, mp, _ = _material_arrays(e_n, mu_p)
    xa, nus = _gap_and_nus(gap, shear_rigidity(mp))
    return _scalar_out(nuG_coefficients(en, mp)[1] * _f_common(xa, nus))


def f3_from_gap(gap: npt.ArrayLike, e_n: npt.ArrayLike, mu_p: npt.ArrayLike) -> FloatOrArray:
    r"""f3 of the collisional dissipation (Table I) from the gap ``x = nu_s(mu_p) - nu``; see :func:`f3`.

    .. math::

        f_3 = \frac{12}{\sqrt{\pi}} \nu G (1 - e^2), \quad \nu = \nu_s - x

    Parameters
    ----------
    gap : array_like
        ``nu_s - nu`` [-], in [0, nu_s].
    e_n : array_like
        Normal restitution [-], in (0, 1].
    mu_p : array_like
        Interparticle friction [-], >= 0 (with 0 < e < 1).

    Returns
    -------
    float or ndarray
        f3 [-].

    References
    ----------
    Berzi & Vescovi (2015), Table I, doi:10.1063/1.4905461.

    Examples
    --------
    >>> float(f3_from_gap(0.636, 0.7, 0.0))
    0.0
    """
    en, mp, _e = _material_arrays(e_n, mu_p)
    xa, nus = _gap_and_nus(gap, shear_rigidity(mp))
    return _scalar_out(nuG_coefficients(en, mp)[2] * _f_common(xa, nus))


def _gap_of(nu: npt.ArrayLike, mu_p: npt.NDArray[np.float64]) -> npt.NDArray[np.float64]:
    nus = np.asarray(shear_rigidity(mu_p))
    nua, nus = _nu_and_gap(nu, nus)
    return nus - nua


def f1(nu: npt.ArrayLike, e_n: npt.ArrayLike, mu_p: npt.ArrayLike) -> FloatOrArray:
    r"""Ratio of pressure to granular temperature, f1 = p/T (Table I, dense limit).

    .. math::

        f_1 = 2 (1 + e_n) \nu G, \qquad G = \nu g_0

    Parameters
    ----------
    nu : array_like
        Volume fraction [-], in [0, nu_s(mu_p)]; ``inf`` at nu_s.
    e_n : array_like
        Normal restitution [-], in (0, 1].
    mu_p : array_like
        Interparticle friction [-], >= 0 (with 0 < e < 1); sets nu_s (:func:`shear_rigidity`).

    Returns
    -------
    float or ndarray
        f1 [-].

    References
    ----------
    Berzi & Vescovi (2015), Table I and Fig. 3, doi:10.1063/1.4905461.

    Examples
    --------
    At nu = 0.2 (g0 Carnahan-Starling): ``2 (1.7) 0.04 (1.8 / (2 0.8^3))``.

    >>> bool(abs(f1(0.2, 0.7, 0.0) - 2 * 1.7 * 0.04 * 1.8 / (2 * 0.8**3)) < 1e-15)
    True
    """
    en, mp, _ = _material_arrays(e_n, mu_p)
    return f1_from_gap(_gap_of(nu, mp), en, mp)


def f2(nu: npt.ArrayLike, e_n: npt.ArrayLike, mu_p: npt.ArrayLike) -> FloatOrArray:
    r"""Ratio of shear stress to T^1/2 times shear rate, f2 = s/(T^1/2 gammaDot) (Table I).

    .. math::

        f_2 = \frac{8 J}{5 \sqrt{\pi}} \nu G

    Parameters
    ----------
    nu : array_like
        Volume fraction [-], in [0, nu_s(mu_p)]; ``inf`` at nu_s.
    e_n : array_like
        Normal restitution [-], in (0, 1].
    mu_p : array_like
        Interparticle friction [-], >= 0 (with 0 < e < 1).

    Returns
    -------
    float or ndarray
        f2 [-].

    References
    ----------
    Berzi & Vescovi (2015), Table I and Fig. 4, doi:10.1063/1.4905461.

    Examples
    --------
    ``f2/f1 = 4 J / (5 sqrt(pi) (1 + e_n))`` at any nu:

    >>> import math
    >>> r = f2(0.55, 0.7, 0.5) / f1(0.55, 0.7, 0.5)
    >>> bool(abs(r - 4 * J(0.7) / (5 * math.sqrt(math.pi) * 1.7)) < 1e-15)
    True
    """
    en, mp, _ = _material_arrays(e_n, mu_p)
    return f2_from_gap(_gap_of(nu, mp), en, mp)


def f3(nu: npt.ArrayLike, e_n: npt.ArrayLike, mu_p: npt.ArrayLike) -> FloatOrArray:
    r"""Coefficient f3 of the collisional dissipation rate Gamma = f3 T^3/2 / L (Table I).

    .. math::

        f_3 = \frac{12}{\sqrt{\pi}} \nu G (1 - e^2)

    Parameters
    ----------
    nu : array_like
        Volume fraction [-], in [0, nu_s(mu_p)]; ``inf`` at nu_s.
    e_n : array_like
        Normal restitution [-], in (0, 1].
    mu_p : array_like
        Interparticle friction [-], >= 0 (with 0 < e < 1); enters through e and nu_s.

    Returns
    -------
    float or ndarray
        f3 [-].

    References
    ----------
    Berzi & Vescovi (2015), Table I, doi:10.1063/1.4905461.

    Examples
    --------
    ``f3/f2 = 15 (1 - e^2) / (2 J)``:

    >>> r = f3(0.5, 0.7, 0.0) / f2(0.5, 0.7, 0.0)
    >>> bool(abs(r - 15 * (1 - 0.49) / (2 * J(0.7))) < 1e-14)
    True
    """
    en, mp, _ = _material_arrays(e_n, mu_p)
    return f3_from_gap(_gap_of(nu, mp), en, mp)


def L_star(nu: npt.ArrayLike, e_n: npt.ArrayLike, mu_p: npt.ArrayLike) -> FloatOrArray:
    r"""Function L* of the correlation length L = max(1, L* gammaDot/T^1/2) (Table I, Eq. 5).

    .. math::

        L^* = \left(\frac{f_2}{f_3}\right)^{1/2}
              \left[\frac{26 (1 - e)}{15} \frac{\nu - 0.49}{\nu_{rcp} - \nu} + 1\right]^{3/2},
        \qquad \nu_{rcp} = 0.64

    ``f2/f3 = 2 J / (15 (1 - e^2))`` does not depend on nu, so L* is regular at nu_s and singular
    at nu_rcp. The model uses it only for nu > 0.49 (L = 1 below); below 0.49 the bracket can
    become negative (for ``26 (1 - e)/15 > 0.64/0.49``): those entries raise ``ValueError``.

    Parameters
    ----------
    nu : array_like
        Volume fraction [-], in [0, 0.64).
    e_n : array_like
        Normal restitution [-], in (0, 1].
    mu_p : array_like
        Interparticle friction [-], >= 0 (with 0 < e < 1).

    Returns
    -------
    float or ndarray
        L* [d].

    References
    ----------
    Berzi & Vescovi (2015), Table I, doi:10.1063/1.4905461; Berzi (2014).

    Examples
    --------
    At the freezing point the bracket is 1: ``L* = (f2/f3)^1/2``.

    >>> bool(abs(L_star(0.49, 0.7, 0.0) - (2 * J(0.7) / (15 * (1 - 0.49))) ** 0.5) < 1e-15)
    True
    """
    en, mp, e = _material_arrays(e_n, mu_p)
    nua = _as_float_array("nu", nu)
    _check_range("nu", nua, 0.0, NU_RCP, hi_open=True, what=" (L* is singular at nu_rcp = 0.64)")
    bracket = np.asarray(correlation_coefficient(e)) * (nua - NU_FREEZE) / (NU_RCP - nua) + 1.0
    bad = np.asarray(bracket <= 0.0)
    if bad.any():
        raise ValueError(
            f"nu = {_first_bad(nua, bad)!r}: the bracket of L* is <= 0 there (L* is used only for nu > 0.49)"
        )
    ratio = 1.0 / np.asarray(dissipation_ratio(en, mp))  # f2/f3
    return _scalar_out(np.sqrt(ratio) * bracket**1.5)


# --------------------------------------------------------------------------- non-local closures
def conductivity_coefficient(e_n: npt.ArrayLike, G: npt.ArrayLike | None = None) -> FloatOrArray:
    r"""Coefficient M of the conductivity ``f4 = (4/sqrt(pi)) nu G M`` (Garzo & Dufty 1999).

    Dense limit (``G = nu g0 -> inf``, the default, as used by Jenkins & Berzi):

    .. math::

        M_\infty = \frac{1 + e}{2} + \frac{9 \pi}{8} \frac{(2 e - 1)(1 + e)^2}{9 + 7 e}

    and for finite G (``G`` given):

    .. math::

        M = \frac{1 + e}{2} + \frac{\pi}{16}
            \frac{[5 + 3 (2 e - 1)(1 + e)^2 G][5 + 6 (1 + e) G]}{(1 + e)(9 + 7 e) G^2}

    **Which restitution.** ``e`` here is the *normal* restitution ``e_n``: the seed (Berzi &
    Vescovi 2015) puts the effective restitution (friction as extra dissipation) only in the
    dissipation coefficient f3 and keeps ``e_n`` in f1, f2 and J; ektFoam keeps that convention
    for f4. (Some papers on frictional spheres use the effective e in f4 too; at e_n = 0.7,
    mu_p = 0.5 that would change M from 1.1439 to 0.8089.)

    Parameters
    ----------
    e_n : array_like
        Normal restitution [-], in (0, 1].
    G : array_like, optional
        ``nu g0`` [-], > 0. Omitted: the dense limit.

    Returns
    -------
    float or ndarray
        M [-].

    References
    ----------
    V. Garzo and J. W. Dufty, Phys. Rev. E 59, 5895 (1999); J. T. Jenkins and D. Berzi,
    Granular Matter 12, 151 (2010).

    Examples
    --------
    >>> round(float(conductivity_coefficient(0.7)), 4)
    1.1439
    """
    en = _as_float_array("e_n", e_n)
    _check_range("e_n", en, 0.0, 1.0, lo_open=True, what=" (normal restitution)")
    if G is None:
        out = (1.0 + en) / 2.0 + (9.0 * np.pi / 8.0) * (2.0 * en - 1.0) * (1.0 + en) ** 2 / (9.0 + 7.0 * en)
        return _scalar_out(out)
    Ga = _as_float_array("G", G)
    _check_range("G", Ga, 0.0, np.inf, lo_open=True, what=" (G = nu g0)")
    num = (5.0 + 3.0 * (2.0 * en - 1.0) * (1.0 + en) ** 2 * Ga) * (5.0 + 6.0 * (1.0 + en) * Ga)
    out = (1.0 + en) / 2.0 + (np.pi / 16.0) * num / ((1.0 + en) * (9.0 + 7.0 * en) * Ga * Ga)
    return _scalar_out(out)


def f4_from_gap(gap: npt.ArrayLike, e_n: npt.ArrayLike, mu_p: npt.ArrayLike) -> FloatOrArray:
    r"""Conductivity f4 of the fluctuation-energy flux from the gap ``x = nu_s - nu``; see :func:`f4`.

    .. math::

        f_4 = \frac{4}{\sqrt{\pi}} M_\infty(e_n)\, \nu G, \quad \nu = \nu_s - x

    Parameters
    ----------
    gap : array_like
        ``nu_s - nu`` [-], in [0, nu_s].
    e_n : array_like
        Normal restitution [-], in (0, 1].
    mu_p : array_like
        Interparticle friction [-], >= 0 (with 0 < e < 1); sets nu_s.

    Returns
    -------
    float or ndarray
        f4 [-].

    Examples
    --------
    >>> float(f4_from_gap(0.636, 0.7, 0.0))
    0.0
    """
    en, mp, _ = _material_arrays(e_n, mu_p)
    xa, nus = _gap_and_nus(gap, shear_rigidity(mp))
    return _scalar_out(nuG_coefficients(en, mp)[3] * _f_common(xa, nus))


def f4(nu: npt.ArrayLike, e_n: npt.ArrayLike, mu_p: npt.ArrayLike) -> FloatOrArray:
    r"""Conductivity f4 of the fluctuation-energy flux ``q = -rho_p d f4 T^1/2 grad T`` (dense limit).

    .. math::

        f_4 = \frac{4}{\sqrt{\pi}} M_\infty(e_n)\, \nu G, \qquad G = \nu g_0

    with :func:`conductivity_coefficient` (Garzo & Dufty 1999, dense limit, normal restitution
    e_n: see there). Like f1, f2 and f3 it is proportional to ``nu G``, so that the ratios
    f4/f1, f2/f1, f3/f1 are constants of the material. The term of the flux in grad nu
    (f5 ~ 1 - e) is not included.

    Parameters
    ----------
    nu : array_like
        Volume fraction [-], in [0, nu_s(mu_p)]; ``inf`` at nu_s.
    e_n : array_like
        Normal restitution [-], in (0, 1].
    mu_p : array_like
        Interparticle friction [-], >= 0 (with 0 < e < 1); sets nu_s.

    Returns
    -------
    float or ndarray
        f4 [-].

    References
    ----------
    Garzo & Dufty (1999); Jenkins & Berzi (2010), Granular Matter 12, 151.

    Examples
    --------
    ``f4/f1 = 2 M / (sqrt(pi) (1 + e_n))`` at any nu:

    >>> import math
    >>> r = f4(0.55, 0.7, 0.5) / f1(0.55, 0.7, 0.5)
    >>> bool(abs(r - 2 * conductivity_coefficient(0.7) / (math.sqrt(math.pi) * 1.7)) < 1e-15)
    True
    """
    en, mp, _ = _material_arrays(e_n, mu_p)
    return f4_from_gap(_gap_of(nu, mp), en, mp)


def correlation_length(
    nu: npt.ArrayLike,
    gamma_dot: npt.ArrayLike,
    T: npt.ArrayLike,
    d: float,
    e_n: npt.ArrayLike,
    mu_p: npt.ArrayLike,
) -> FloatOrArray:
    r"""Correlation length of extended kinetic theory, dimensional (Eq. 5 of the seed).

    .. math::

        L = d \max\left(1, L^*(\nu) \frac{d \dot\gamma}{T^{1/2}}\right) \; (\nu > 0.49),
        \qquad L = d \; (\nu \le 0.49)

    In simple shear (production = dissipation) this is the ``L`` of Eq. 8,
    :meth:`ektfoam.EKT.correlation_length` times d. ``T = 0`` with ``gamma_dot > 0`` gives
    ``inf`` on the correlated branch; ``T = 0`` and ``gamma_dot = 0`` give d (no shear, no
    correlation built).

    Parameters
    ----------
    nu : array_like
        Volume fraction [-], in [0, 0.64).
    gamma_dot : array_like
        Shear rate |gammaDot| [1/s], >= 0.
    T : array_like
        Granular temperature [m2/s2], >= 0.
    d : float
        Grain diameter [m], > 0.
    e_n, mu_p : array_like
        Material (see :func:`check_material`).

    Returns
    -------
    float or ndarray
        L [m], >= d.

    References
    ----------
    Berzi & Vescovi (2015), Eq. 5 and Table I; Jenkins (2006, 2007).

    Examples
    --------
    >>> float(correlation_length(0.3, 10.0, 1e-4, 1e-3, 0.7, 0.5))
    0.001
    """
    en, mp, _ = _material_arrays(e_n, mu_p)
    dd = _real_scalar("d", d)
    if not (np.isfinite(dd) and dd > 0.0):
        raise ValueError(f"d = {dd!r} is outside the legal range (0, inf) (grain diameter [m])")
    nua = _as_float_array("nu", nu)
    gd = _as_float_array("gamma_dot", gamma_dot)
    Ta = _as_float_array("T", T)
    _check_range("nu", nua, 0.0, NU_RCP, hi_open=True, what=" (L* is singular at nu_rcp = 0.64)")
    _check_range("gamma_dot", gd, 0.0, np.inf, what=" (shear rate [1/s])")
    _check_range("T", Ta, 0.0, np.inf, what=" (granular temperature [m2/s2])")
    nua, gd, Ta, en, mp = np.broadcast_arrays(nua, gd, Ta, en, mp)
    ell = np.ones(nua.shape)
    rigid = nua > NU_FREEZE
    if rigid.any():
        with np.errstate(divide="ignore", invalid="ignore"):
            ratio = np.where(gd[rigid] > 0.0, dd * gd[rigid] / np.sqrt(Ta[rigid]), 0.0)
        ell[rigid] = np.maximum(1.0, np.asarray(L_star(nua[rigid], en[rigid], mp[rigid])) * ratio)
    return _scalar_out(dd * ell)


def _ln_f1_gap(
    x: npt.NDArray[np.float64],
    nu: npt.NDArray[np.float64],
    lnx: npt.NDArray[np.float64],
    lnnu: npt.NDArray[np.float64],
    ln2f: npt.NDArray[np.float64],
    nu_s: npt.NDArray[np.float64],
) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]:
    """ln f1 and d ln f1 / du at u = ln(x/nu) (monotone decreasing in u)."""
    N, xg = _xg0_and_slope(x, nu_s)
    with np.errstate(divide="ignore"):
        lnf1 = ln2f + 2.0 * lnnu + np.log(N) - lnx
    slope = -(2.0 * x + nu * xg) / nu_s
    return lnf1, slope


def _from_u(u: npt.NDArray[np.float64], nu_s: npt.NDArray[np.float64]) -> tuple[npt.NDArray[np.float64], ...]:
    """(x, nu, ln x, ln nu) from u = ln(x/nu) with nothing overflowing (q = e^-|u|)."""
    q = np.exp(-np.abs(u))
    l1 = np.log1p(q)
    neg = u <= 0.0
    big = nu_s / (1.0 + q)
    small = big * q
    lnnus = np.log(nu_s)
    return (
        np.where(neg, small, big),
        np.where(neg, big, small),
        lnnus - l1 + np.minimum(u, 0.0),
        lnnus - l1 - np.maximum(u, 0.0),
    )


def volume_fraction_from_f1(
    f1_value: npt.ArrayLike, e_n: npt.ArrayLike, mu_p: npt.ArrayLike
) -> tuple[FloatOrArray, FloatOrArray]:
    r"""Invert ``f1(nu) = p/(rho_p T)``: the volume fraction and its gap to shear rigidity.

    ``f1 = 2 (1 + e_n) nu^2 g0(nu)`` rises monotonically from 0 at nu = 0 to infinity at nu_s,
    so every ``f1 >= 0`` has exactly one ``nu`` in [0, nu_s]. The equation is solved for
    ``u = ln(x/nu)`` (x = nu_s - nu) by safeguarded Newton, so both ``nu`` and ``x`` are exact
    to rounding at either end (``x ~ 4 (1 + e_n) nu_s^2 / f1`` as f1 -> inf, ``nu ~ (f1 /
    (2 (1 + e_n)))^1/2`` as f1 -> 0).

    Domain and failure modes: ``f1 = 0`` gives (0, nu_s), ``f1 = inf`` (T = 0 under pressure)
    gives (nu_s, 0); negative or NaN f1 raise ``ValueError`` (a negative pressure or temperature
    has no volume fraction: clamp upstream, as the OpenFOAM model does with pMin).

    Parameters
    ----------
    f1_value : array_like
        ``p/(rho_p T)`` [-], in [0, inf].
    e_n, mu_p : array_like
        Material (see :func:`check_material`).

    Returns
    -------
    (nu, gap) : tuple of float or ndarray
        Volume fraction and ``nu_s - nu`` [-].

    Examples
    --------
    >>> nu, x = volume_fraction_from_f1(f1(0.55, 0.7, 0.5), 0.7, 0.5)
    >>> bool(abs(nu - 0.55) < 1e-15)
    True
    """
    en, mp, _ = _material_arrays(e_n, mu_p)
    ya = _as_float_array("f1", f1_value)
    _check_range("f1", ya, 0.0, np.inf, what=" (f1 = p/(rho_p T); negative pressure or temperature)")
    ya, en, mp = np.broadcast_arrays(ya, en, mp)
    shape = ya.shape
    y = ya.ravel().astype(np.float64)
    en_f = en.ravel().astype(np.float64)
    nus = np.asarray(shear_rigidity(mp.ravel()), dtype=np.float64).reshape(-1)
    nu = np.zeros_like(y)
    x = nus.copy()
    inf = np.isinf(y)
    nu[inf], x[inf] = nus[inf], 0.0
    reg = (y > 0.0) & ~inf
    if reg.any():
        yr, nr, c1 = y[reg], nus[reg], 2.0 * (1.0 + en_f[reg])
        target = np.log(yr)
        ln2f = np.log(c1)
        # initial guess from the asymptote that applies (dilute: nu = sqrt(f1/c1); dense: x = 2 c1 nu_s^2/f1)
        nu_dil = np.minimum(np.sqrt(yr / c1), 0.5 * nr)
        x_den = np.minimum(2.0 * c1 * nr * nr / yr, 0.5 * nr)
        dense = yr > 2.0 * c1 * nr * nr / (0.5 * nr)
        u = np.where(dense, np.log(x_den) - np.log(nr - x_den), np.log(nr - nu_dil) - np.log(nu_dil))
        lo = np.full_like(u, -1500.0)
        hi = np.full_like(u, 1500.0)
        act = np.arange(u.size)  # Newton runs only on the entries not yet converged
        ua, la, ha, ta, na, fa = u, lo, hi, target, nr, ln2f
        for _ in range(200):
            xx, nn, lx, ln_ = _from_u(ua, na)
            g, slope = _ln_f1_gap(xx, nn, lx, ln_, fa, na)
            r = g - ta
            exact = r == 0.0
            pos = r > 0.0  # f1 too large: nu too large: u too small
            la = np.where(pos, ua, la)
            ha = np.where(pos | exact, ha, ua)
            with np.errstate(invalid="ignore", divide="ignore"):
                un = ua - r / slope
            bis = ~exact & (~np.isfinite(un) | (un <= la) | (un >= ha))
            un = np.where(bis, 0.5 * (la + ha), np.where(exact, ua, un))
            small = np.abs(un - ua) <= 4e-16 * np.maximum(1.0, np.abs(ua))
            done = exact | (small & ~bis) | (ha - la <= 4e-16 * np.maximum(1.0, np.abs(ua)))
            u[act] = un
            keep = ~done
            if not keep.any():
                break
            act, ua, la, ha, ta, na, fa = act[keep], un[keep], la[keep], ha[keep], ta[keep], na[keep], fa[keep]
        else:  # pragma: no cover - the bracket halves at worst, 200 steps exhaust it
            raise RuntimeError("volume_fraction_from_f1 did not converge (internal error, please report)")
        xx, nn, _, _ = _from_u(u, nr)
        nu[reg], x[reg] = nn, xx
    return _scalar_out(nu.reshape(shape)), _scalar_out(x.reshape(shape))


def volume_fraction_from_pressure(
    p: npt.ArrayLike, T: npt.ArrayLike, rho_p: float, e_n: npt.ArrayLike, mu_p: npt.ArrayLike
) -> FloatOrArray:
    r"""Volume fraction from pressure and granular temperature, ``p = rho_p f1(nu) T``.

    Parameters
    ----------
    p : array_like
        Granular pressure [Pa], >= 0.
    T : array_like
        Granular temperature [m2/s2], >= 0 (``T = 0`` with ``p > 0``: nu_s; ``p = 0``: 0).
    rho_p : float
        Grain density [kg/m3], > 0.
    e_n, mu_p : array_like
        Material.

    Returns
    -------
    float or ndarray
        nu [-], in [0, nu_s]. Close to nu_s use :func:`volume_fraction_from_f1` for the gap.

    Examples
    --------
    >>> T = 1e-4
    >>> p = 2500 * f1(0.5, 0.7, 0.5) * T
    >>> bool(abs(volume_fraction_from_pressure(p, T, 2500, 0.7, 0.5) - 0.5) < 1e-15)
    True
    """
    rp = _real_scalar("rho_p", rho_p)
    if not (np.isfinite(rp) and rp > 0.0):
        raise ValueError(f"rho_p = {rp!r} is outside the legal range (0, inf) (grain density [kg/m3])")
    pa = _as_float_array("p", p)
    Ta = _as_float_array("T", T)
    _check_range("p", pa, 0.0, np.inf, what=" (granular pressure [Pa])")
    _check_range("T", Ta, 0.0, np.inf, what=" (granular temperature [m2/s2])")
    with np.errstate(divide="ignore", invalid="ignore"):
        y = np.where(pa > 0.0, pa / (rp * Ta), 0.0)
    return volume_fraction_from_f1(y, e_n, mu_p)[0]
