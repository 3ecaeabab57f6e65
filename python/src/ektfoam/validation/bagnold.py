"""Analytic references for steady uniform flow down an inclined plane.

A layer of depth ``h`` flows down a plane inclined at ``theta``; ``z`` is the distance from
the bed (normal to it). In steady uniform flow the momentum balance gives, with the
bulk density ``rho`` and zero stress at the free surface,

.. math::

    \\tau(z) = \\rho g \\sin\\theta (h - z), \\qquad p(z) = \\rho g \\cos\\theta (h - z),

so the stress ratio is ``tan(theta)`` at every depth. With a local mu(I) law the inertial
number is then uniform, ``mu(I_theta) = tan(theta)``, and
``gammaDot = I_theta sqrt(p / rho_p) / d`` integrates to the Bagnold profile

.. math::

    u(z) = \\frac{2}{3} \\frac{I_\\theta \\sqrt{\\phi g \\cos\\theta}}{d}
           \\left[h^{3/2} - (h - z)^{3/2}\\right], \\qquad \\phi = \\rho / \\rho_p,

whose depth average is ``0.6 u(h)``. No steady flow exists for ``tan(theta) <= mu_s``
(the layer stops) nor for ``tan(theta) >= mu_inf`` where mu(I) saturates (it accelerates).
A Newtonian film of kinematic viscosity ``nu`` has the Nusselt (half-Poiseuille) profile
``u(z) = g sin(theta) z (2h - z) / (2 nu)``, depth average ``(2/3) u(h)``.

References: Bagnold (1954), Proc. R. Soc. A 225, 49; GDR MiDi (2004), Eur. Phys. J. E 14,
341; Jop, Forterre & Pouliquen (2006), Nature 441, 727.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any, Protocol

import numpy as np
from numpy.typing import ArrayLike, NDArray

#: default gravity [m/s2]
G = 9.81


class MuILaw(Protocol):
    """What the references need from a mu(I) curve (``ektfoam.EKT`` and the closed forms)."""

    mu_s: float
    mu_inf: float

    def mu(self, I: ArrayLike) -> ArrayLike: ...


def _check_angle(theta_deg: float) -> float:
    if not (0.0 < theta_deg < 90.0) or not math.isfinite(theta_deg):
        raise ValueError(f"theta = {theta_deg!r} deg: the inclination must be in (0, 90) deg")
    return math.radians(theta_deg)


def _check_positive(**values: float) -> None:
    for name, value in values.items():
        if not (math.isfinite(value) and value > 0):
            raise ValueError(f"{name} = {value!r}: must be finite and > 0")


def angle_range(law: MuILaw) -> tuple[float, float]:
    """Angles [deg] between which a steady uniform flow exists: ``(atan mu_s, atan mu_inf)``."""
    return math.degrees(math.atan(law.mu_s)), math.degrees(math.atan(law.mu_inf))


def inertial_number(
    law: MuILaw | Callable[[float], Any],
    theta_deg: float,
    mu_s: float | None = None,
    mu_inf: float | None = None,
    I_min: float = 1e-12,
    I_max: float = 1e6,
    rtol: float = 1e-13,
) -> float:
    """The inertial number ``I_theta`` of steady flow at ``theta``: ``mu(I_theta) = tan(theta)``.

    Solved by Brent's method on ``log I`` (mu increases with I).

    Parameters
    ----------
    law : object with ``mu(I)``, ``mu_s``, ``mu_inf``, or a callable ``mu(I)``
        The mu(I) curve. With a bare callable, ``mu_s`` and ``mu_inf`` may be given, else
        they are taken as ``mu(I_min)`` and ``mu(I_max)``.
    theta_deg : float
        Inclination [deg].
    I_min, I_max : float
        Bracket of the search [-].
    rtol : float
        Relative tolerance on I.

    Raises
    ------
    ValueError
        ``tan(theta)`` is not strictly between ``mu_s`` and ``mu_inf``: no steady flow.

    Examples
    --------
    The closed form of Jop, Forterre & Pouliquen (2006) inverts by hand:
    ``I = I_0 (tan theta - mu_s)/(mu_2 - tan theta)``.

    >>> jfp = lambda I: 0.38 + 0.26 / (0.279 / I + 1)
    >>> t = math.tan(math.radians(25))
    >>> round(inertial_number(jfp, 25, 0.38, 0.64) / (0.279 * (t - 0.38) / (0.64 - t)), 12)
    1.0
    """
    from scipy.optimize import brentq

    theta = _check_angle(theta_deg)
    mu: Callable[[float], Any] = law if callable(law) and not hasattr(law, "mu") else law.mu
    if mu_s is None:
        mu_s = float(getattr(law, "mu_s", mu(I_min)))
    if mu_inf is None:
        mu_inf = float(getattr(law, "mu_inf", mu(I_max)))
    t = math.tan(theta)
    lo, hi = math.degrees(math.atan(mu_s)), math.degrees(math.atan(mu_inf))
    if not (mu_s < t < mu_inf):
        raise ValueError(
            f"theta = {theta_deg:g} deg: no steady uniform flow, tan(theta) = {t:.6g} must be "
            f"between mu_s = {mu_s:.6g} and mu_inf = {mu_inf:.6g} (angles {lo:.3f} to {hi:.3f} deg)"
        )
    f = lambda s: float(mu(math.exp(s))) - t  # noqa: E731
    a, b = math.log(I_min), math.log(I_max)
    if f(a) >= 0 or f(b) <= 0:
        raise ValueError(
            f"theta = {theta_deg:g} deg: mu(I) - tan(theta) does not change sign on "
            f"[{I_min:g}, {I_max:g}] (mu = {f(a) + t:.6g} .. {f(b) + t:.6g}); widen I_min, I_max"
        )
    s = brentq(f, a, b, xtol=rtol * 1e-3, rtol=4 * np.finfo(float).eps, maxiter=500)
    return math.exp(s)


def bagnold_prefactor(I_theta: float, theta_deg: float, d: float, phi: float, g: float = G) -> float:
    """``A = (2/3) I_theta sqrt(phi g cos(theta)) / d`` [1/(m^1/2 s)], so ``u = A (h^1.5 - (h-z)^1.5)``."""
    theta = _check_angle(theta_deg)
    _check_positive(I_theta=I_theta, d=d, phi=phi, g=g)
    return 2.0 / 3.0 * I_theta * math.sqrt(phi * g * math.cos(theta)) / d


def bagnold_velocity(
    z: ArrayLike, h: float, theta_deg: float, I_theta: float, d: float, phi: float, g: float = G
) -> NDArray[np.float64]:
    """The Bagnold velocity profile ``u(z)`` [m/s] of a layer of depth ``h``.

    .. math:: u(z) = \\frac{2}{3} \\frac{I_\\theta \\sqrt{\\phi g \\cos\\theta}}{d}
              \\left[h^{3/2} - (h - z)^{3/2}\\right]

    Parameters
    ----------
    z : array_like
        Distance from the bed [m], in ``[0, h]``.
    h : float
        Layer depth [m].
    theta_deg : float
        Inclination [deg].
    I_theta : float
        Inertial number with ``mu(I_theta) = tan(theta)`` [-] (see :func:`inertial_number`).
    d : float
        Grain diameter [m].
    phi : float
        Solid volume fraction ``rho / rho_p`` of the bulk density the case uses [-].
    g : float
        Gravity [m/s2].

    Examples
    --------
    >>> u = bagnold_velocity([0.0, 1.0], 1.0, 30.0, 0.3, 1.0, 0.6, g=1.0)
    >>> float(u[0]), round(float(u[1]), 12) == round(0.2 * math.sqrt(0.6 * math.cos(math.pi/6)), 12)
    (0.0, True)
    """
    _check_positive(h=h)
    z = np.asarray(z, dtype=float)
    if np.any(z < -1e-12 * h) or np.any(z > h * (1 + 1e-12)):
        raise ValueError(f"z must lie in [0, h = {h:g}] m (got {z.min():g} .. {z.max():g})")
    depth = np.clip(h - z, 0.0, None)
    return bagnold_prefactor(I_theta, theta_deg, d, phi, g) * (h**1.5 - depth**1.5)


def bagnold_surface_velocity(h: float, theta_deg: float, I_theta: float, d: float, phi: float, g: float = G) -> float:
    """``u(h) = (2/3) I_theta sqrt(phi g cos theta) h^1.5 / d`` [m/s]."""
    _check_positive(h=h)
    return bagnold_prefactor(I_theta, theta_deg, d, phi, g) * h**1.5


def bagnold_mean_velocity(h: float, theta_deg: float, I_theta: float, d: float, phi: float, g: float = G) -> float:
    """Depth-averaged Bagnold velocity ``(1/h) int_0^h u dz = 0.6 u(h)`` [m/s]."""
    return 0.6 * bagnold_surface_velocity(h, theta_deg, I_theta, d, phi, g)


def bagnold_shear_rate(
    z: ArrayLike, h: float, theta_deg: float, I_theta: float, d: float, phi: float, g: float = G
) -> NDArray[np.float64]:
    """``du/dz = I_theta sqrt(phi g cos(theta) (h - z)) / d`` [1/s]."""
    theta = _check_angle(theta_deg)
    z = np.asarray(z, dtype=float)
    return I_theta * np.sqrt(phi * g * math.cos(theta) * np.clip(h - z, 0.0, None)) / d


def nusselt_velocity(z: ArrayLike, h: float, theta_deg: float, nu: float, g: float = G) -> NDArray[np.float64]:
    """Newtonian film: ``u(z) = g sin(theta) z (2 h - z) / (2 nu)`` [m/s].

    Examples
    --------
    >>> round(float(nusselt_velocity(1.0, 1.0, 30.0, 0.25, g=1.0)), 12)
    1.0
    """
    theta = _check_angle(theta_deg)
    _check_positive(h=h, nu=nu, g=g)
    z = np.asarray(z, dtype=float)
    return g * math.sin(theta) * z * (2 * h - z) / (2 * nu)


def nusselt_mean_velocity(h: float, theta_deg: float, nu: float, g: float = G) -> float:
    """Depth average of the Nusselt film, ``g sin(theta) h^2 / (3 nu)`` [m/s]."""
    theta = _check_angle(theta_deg)
    _check_positive(h=h, nu=nu, g=g)
    return g * math.sin(theta) * h * h / (3 * nu)


def hydrostatic_pressure(z: ArrayLike, h: float, theta_deg: float, rho: float, g: float = G) -> NDArray[np.float64]:
    """``p(z) = rho g cos(theta) (h - z)`` [Pa] (divide by ``rho`` for the kinematic pressure)."""
    theta = _check_angle(theta_deg)
    z = np.asarray(z, dtype=float)
    return rho * g * math.cos(theta) * (h - z)


__all__ = [
    "G",
    "MuILaw",
    "angle_range",
    "inertial_number",
    "bagnold_prefactor",
    "bagnold_velocity",
    "bagnold_surface_velocity",
    "bagnold_mean_velocity",
    "bagnold_shear_rate",
    "nusselt_velocity",
    "nusselt_mean_velocity",
    "hydrostatic_pressure",
]
