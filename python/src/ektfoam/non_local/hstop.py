r"""Stopping height h_stop(theta) of non-local EKT on an incline, and Pouliquen's flow rule.

How h_stop is found. Steady flowing layers form a branch that, as the depth decreases, ends on
the static layer: the flow's amplitude (surface speed, temperature) vanishes at h_stop while
the volume fraction tends to nu_s everywhere. At that end the energy balance is *linear* in
``V = T^1/2`` with ``nu = nu_s`` and ``P`` proportional to the depth ``eta`` below the surface::

    (eta V')' + kappa^2 eta V = 0,   kappa^2 = K S_s / a,   S_s = tan^2(theta)/K^2 - R/ell(nu_s)

regular at the surface, with the base condition ``a V' = B_w V`` at ``eta = h``. Its regular
solution is ``V = J0(kappa eta)``, so h_stop solves

    J1(z)/J0(z) = beta = -B_w(nu_s, tan theta)/(a kappa),     h_stop = z/kappa  (in d),

with one root z in (0, j0,1 = 2.405) when the base drains energy (B_w < 0) and none when it
feeds it (then h_stop = 0: the layer flows at any depth). Consequences, all checked against the
nonlinear solver in the tests:

* h_stop -> inf as theta -> theta_1 = atan(mu_s) (S_s -> 0), like ``(tan theta - mu_s)^-1/2``;
* h_stop -> 0 at theta_2 where B_w(nu_s, tan theta_2) = 0: for a Johnson-Jackson base
  ``tan theta_2 = pi (phi' (1 - e_w^2)/8)^1/2 / (c1 nu_s nu_max)``; theta_2 exists within the
  steady window only if tan theta_2 < mu_inf;
* a no-slip adiabatic base (B_w = 0) has no h_stop.

The bracket reported by :func:`hstop` comes from the nonlinear solver: it finds a flowing
solution at ``(1 + eps) h_stop`` and its amplitude, extrapolated, vanishes at h_stop.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from scipy.optimize import brentq
from scipy.special import j0, j1

from .. import checks
from ..checks import Range
from .grains import G_RANGE, THETA_RANGE, Grains, as_grains
from .layers import NoSteadyFlow, Profile, incline, incline_continued
from .walls import JohnsonJackson, Wall, as_wall

__all__ = ["HStop", "hstop_linear", "hstop", "theta_window", "theta_2", "flow_rule_point"]

J01 = 2.404825557695773  # first zero of J0


@dataclass(frozen=True)
class HStop:
    """h_stop at one angle: the value [m] (``inf`` or 0 where it does not exist) and how it was found."""

    theta_deg: float
    h_stop: float
    h_stop_d: float
    status: str  # 'finite', 'none' (flows at any depth), 'stops' (below atan mu_s), 'accelerates'
    bracket: tuple[float, float] | None = None  # [no flow, flow] in d from solver runs
    kappa: float | None = None
    beta: float | None = None


def _theta(theta_deg: object) -> float:
    return checks.real("theta_deg", theta_deg, THETA_RANGE, unit="deg", what="inclination")


def theta_window(grains: Grains) -> tuple[float, float]:
    """(atan mu_s, atan mu_inf) [deg]: the angles with a dense steady state."""
    grains = as_grains(grains)
    return math.degrees(math.atan(grains.mu_s)), math.degrees(math.atan(grains.mu_inf))


def theta_2(grains: Grains, base: Wall) -> float | None:
    """Angle [deg] where the base stops draining energy from a layer at nu_s (h_stop = 0), or None."""
    grains = as_grains(grains)
    base = as_wall(base)
    if not isinstance(base, JohnsonJackson):
        return None
    wall = base.with_nu_max(grains.nu_s)
    return math.degrees(math.atan(wall.sink_threshold_mu(grains.nu_s, grains.c1)))


def hstop_linear(grains: Grains, theta_deg: float, base: Wall) -> HStop:
    """h_stop from the static-limit bifurcation (closed form with Bessel functions; see the module)."""
    grains = as_grains(grains)
    theta_deg = _theta(theta_deg)
    base = as_wall(base)
    mu = math.tan(math.radians(theta_deg))
    _lo, _hi = theta_window(grains)
    if mu <= grains.mu_s:
        return HStop(theta_deg, math.inf, math.inf, "stops")
    if mu >= grains.mu_inf:
        return HStop(theta_deg, math.nan, math.nan, "accelerates")
    wall = base.with_nu_max(grains.nu_s) if isinstance(base, JohnsonJackson) else base
    S_s = float(grains.net_source(grains.nu_s, mu))
    kappa = math.sqrt(grains.K * S_s / grains.a)
    Bw = wall.flux_factor(grains.nu_s, mu, grains.c1)
    if Bw >= 0.0:
        return HStop(theta_deg, 0.0, 0.0, "none", kappa=kappa, beta=-Bw / (grains.a * kappa))
    beta = -Bw / (grains.a * kappa)
    z = brentq(lambda t: j1(t) - beta * j0(t), 1e-300, J01, xtol=1e-15, rtol=1e-15)
    hd = z / kappa
    return HStop(theta_deg, hd * grains.d, hd, "finite", kappa=kappa, beta=beta)


def hstop(grains: Grains, theta_deg: float, base: Wall, *, check: bool = True, eps: float = 0.05) -> HStop:
    """h_stop at one angle; with ``check`` the nonlinear solver brackets it.

    The bracket ``[h_no, h_yes]`` (in d): ``h_yes = (1 + eps) h_stop`` carries a converged flowing
    solution; ``h_no = h_stop`` is where the amplitude of that branch vanishes (below it the
    only steady state is the static layer). Raises :class:`NoSteadyFlow` if the solver finds no
    flow at ``(1 + eps) h_stop`` (a failed check is an error, not a silent value).
    """
    eps = checks.real("eps", eps, Range(0.0, 1.0, lo_open=True), what="relative depth above h_stop of the check")
    out = hstop_linear(grains, theta_deg, base)
    if not check or out.status != "finite":
        return out
    h_yes = (1.0 + eps) * out.h_stop
    try:
        incline_continued(grains, theta_deg, h_yes, base)
    except NoSteadyFlow as exc:
        raise NoSteadyFlow(
            f"theta = {theta_deg:g} deg: h_stop = {out.h_stop_d:.4g} d not confirmed, no flowing solution at "
            f"(1 + {eps:g}) h_stop = {h_yes / grains.d:.4g} d: {exc}",
            exc.reason,
        ) from None
    return HStop(
        out.theta_deg, out.h_stop, out.h_stop_d, out.status, (out.h_stop_d, h_yes / grains.d), out.kappa, out.beta
    )


def _flowing(grains: Grains, theta_deg: float, h: float, base: Wall, **kw: object) -> Profile | None:
    """A flowing solution at depth h (continuation if needed), or None."""
    try:
        return incline_continued(grains, theta_deg, h, base, **kw)
    except NoSteadyFlow:
        return None


def flow_rule_point(
    grains: Grains, theta_deg: float, h: float, base: Wall, g: float = 9.81, guess: Profile | None = None
) -> tuple[float, Profile]:
    """Froude number ``u_mean / sqrt(g h cos theta)`` of the steady layer (and the profile)."""
    grains = as_grains(grains)
    theta_deg = _theta(theta_deg)
    h = checks.positive("h", h, unit="m", what="layer depth")
    g = checks.real("g", g, G_RANGE, unit="m/s2", what="gravity")
    base = as_wall(base)
    prof = (
        incline(grains, theta_deg, h, base, g=g, guess=guess)
        if guess is not None
        else _flowing(grains, theta_deg, h, base, g=g)
    )
    if prof is None:
        raise NoSteadyFlow(f"theta = {theta_deg:g} deg, h = {h / grains.d:.4g} d: no flowing solution")
    return prof.u_mean / math.sqrt(g * h * math.cos(math.radians(theta_deg))), prof
