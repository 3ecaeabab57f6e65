"""A granular material for the non-local solver: the seed's constants plus grain size and density."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import numpy.typing as npt

from .. import checks, theory
from ..checks import Range
from ..model import EKT

__all__ = ["Grains", "as_grains", "THETA_RANGE", "G_RANGE", "TOL_RANGE"]

#: Legal inclination [deg] of every incline function and command: a slope, not flat, not vertical.
THETA_RANGE = Range(0.0, 90.0, lo_open=True, hi_open=True)
#: Legal gravity [m/s2] of every non-local function and command (``incline``, ``flow_rule_point``,
#: ``nonlocal-incline --g``, ``hstop --g``): > 0 (nothing drives a layer without it) and at most
#: 1e6 m/s2, 1e5 Earth gravities, beyond any centrifuge used for granular flows; far above, the
#: SI profile (fluxes ``rho_p (g d)^3/2``) overflows a double.
G_RANGE = Range(0.0, 1e6, lo_open=True)
#: Legal relative tolerance of the collocation solver (scipy's solve_bvp): it cannot reach below
#: ~1e-13 in double precision (it raises anything below 2.2e-14 to that and warns), and above
#: 1e-2 the reference is no reference.
TOL_RANGE = Range(1e-13, 1e-2)


@dataclass(frozen=True)
class Grains:
    """Material of the non-local EKT problems.

    Parameters
    ----------
    e_n : float
        Normal restitution [-], in (0, 1].
    mu_p : float
        Interparticle friction [-], >= 0 (with 0 < e < 1).
    d : float
        Grain diameter [m], > 0.
    rho_p : float
        Grain density [kg/m3], > 0.

    Attributes
    ----------
    local : EKT
        The local (simple-shear) theory of the same material: nu_s, mu_s, mu_inf, ...
    c1, c2, c3, c4 : float
        ``f_i = c_i nu G`` (:func:`ektfoam.theory.nuG_coefficients`).
    K : float
        ``f2/f1``: in any steady shear flow ``s/p = K gammaDot d / T^1/2``.
    R : float
        ``f3/f2``.
    a : float
        ``2 c4/c1``: the energy flux is ``q = -rho_p d a p/rho_p dV/dy`` with ``V = T^1/2``.
    """

    e_n: float
    mu_p: float
    d: float = 1e-3
    rho_p: float = 2500.0
    local: EKT = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        theory.check_material(self.e_n, self.mu_p)
        checks.positive("d", self.d, unit="m", what="grain diameter")
        checks.positive("rho_p", self.rho_p, unit="kg/m3", what="grain density")
        object.__setattr__(self, "local", EKT(self.e_n, self.mu_p))

    # constants (cheap properties: the EKT object is built once)
    @property
    def coefficients(self) -> tuple[float, float, float, float]:
        return tuple(float(c) for c in theory.nuG_coefficients(self.e_n, self.mu_p))  # type: ignore[return-value]

    @property
    def c1(self) -> float:
        return self.coefficients[0]

    @property
    def K(self) -> float:
        c1, c2, _, _ = self.coefficients
        return c2 / c1

    @property
    def R(self) -> float:
        return self.local.R

    @property
    def a(self) -> float:
        c1, _, _, c4 = self.coefficients
        return 2.0 * c4 / c1

    @property
    def nu_s(self) -> float:
        return self.local.nu_s

    @property
    def mu_s(self) -> float:
        return self.local.mu_s

    @property
    def mu_inf(self) -> float:
        return self.local.mu_inf

    # state functions (dimensionless: lengths in d)
    def volume_fraction(self, ratio: npt.ArrayLike) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]:
        """(nu, nu_s - nu) from ``f1 = p/(rho_p T)`` (:func:`ektfoam.theory.volume_fraction_from_f1`)."""
        nu, x = theory.volume_fraction_from_f1(ratio, self.e_n, self.mu_p)
        return np.asarray(nu, dtype=float), np.asarray(x, dtype=float)

    def ell(self, nu: npt.ArrayLike, mu: npt.ArrayLike) -> npt.NDArray[np.float64]:
        """Correlation length in grains, ``L/d``, in a shear flow of stress ratio mu.

        ``gammaDot d/T^1/2 = mu/K`` in any shear flow with s = rho_p d f2 T^1/2 gammaDot and
        p = rho_p f1 T, so Eq. 5 becomes ``L/d = max(1, L*(nu) mu/K)`` (nu > 0.49).
        """
        mu_a = np.asarray(mu, dtype=float)
        return np.asarray(theory.correlation_length(nu, np.abs(mu_a) / self.K, 1.0, 1.0, self.e_n, self.mu_p))

    def net_source(self, nu: npt.ArrayLike, mu: npt.ArrayLike) -> npt.NDArray[np.float64]:
        """``S = mu^2/K^2 - R/ell``: production minus dissipation is ``(K/d) P V S`` per rho_p."""
        mu_a = np.asarray(mu, dtype=float)
        return mu_a * mu_a / self.K**2 - self.R / self.ell(nu, mu_a)

    def local_volume_fraction(self, mu: float) -> float:
        """Volume fraction of the local (Bagnold) state of stress ratio mu: ``ell = R K^2/mu^2``.

        Raises ``ValueError`` outside (mu_s, mu_inf): no dense steady local state there.
        """
        if not self.mu_s < mu < self.mu_inf:
            raise ValueError(
                f"stress ratio {mu:.6g} is outside (mu_s, mu_inf) = ({self.mu_s:.6g}, {self.mu_inf:.6g}): "
                "no steady dense state"
            )
        B = (self.mu_inf / mu) ** 2  # mu = mu_inf B^-1/2
        acoef = float(theory.correlation_coefficient(self.local.e))
        return (theory.NU_FREEZE * acoef + theory.NU_RCP * (B - 1.0)) / (acoef + B - 1.0)


def as_grains(value: object, name: str = "grains") -> Grains:
    """``value`` if it is a :class:`Grains`; else an InputError naming the argument (the non-local API's check)."""
    return checks.kind(name, value, Grains, "a material Grains(e_n, mu_p[, d, rho_p])")
