"""Shared checks of non-local profiles: balances recomputed from the returned fields."""
from __future__ import annotations

import math
from typing import Callable

import numpy as np
import pytest
from scipy.integrate import cumulative_simpson, simpson

from ektfoam import theory
from ektfoam.non_local.layers import Profile

G = 9.81


def _tail(y: np.ndarray, f: np.ndarray) -> np.ndarray:
    """int_y^h f dy' on the profile's grid (Simpson)."""
    c = cumulative_simpson(f, x=y, initial=0.0)
    return c[-1] - c


def _check_identities(prof: Profile, tol: float = 1e-6) -> None:
    prm = prof.params
    e_n, mu_p, d, rho_p = prm["e_n"], prm["mu_p"], prm["d"], prm["rho_p"]
    th = math.radians(prm["theta_deg"])
    rho_bal = prof.nu if prm["density"] == "variable" else np.full_like(prof.nu, prm["rho"] / rho_p)
    w = _tail(prof.y, rho_bal)
    p_ref = rho_p * G * math.cos(th) * w
    s_ref = rho_p * G * math.sin(th) * w
    assert np.max(np.abs(prof.p - p_ref)) <= tol * np.max(p_ref)
    assert np.max(np.abs(prof.s - s_ref)) <= tol * np.max(s_ref)
    # constitutive relations (f1 from the returned nu; s with du/dy from the returned u)
    f1 = np.asarray(theory.f1(prof.nu, e_n, mu_p))
    assert np.max(np.abs(prof.p - rho_p * f1 * prof.T)) <= tol * np.max(prof.p)
    f2 = np.asarray(theory.f2(prof.nu, e_n, mu_p))
    assert np.max(np.abs(prof.s - rho_p * d * f2 * np.sqrt(prof.T) * prof.gamma_dot)) <= tol * np.max(prof.s)
    # and gamma_dot is du/dy of the returned u: integrated (Simpson) ...
    du = cumulative_simpson(prof.gamma_dot, x=prof.y, initial=0.0)
    assert np.max(np.abs(prof.u - prof.u[0] - du)) <= tol * np.max(np.abs(prof.u))
    # ... and differentiated (second-order differences: a looser sanity check of the same)
    dudy = np.gradient(prof.u, prof.y, edge_order=2)
    assert np.max(np.abs(prof.s - rho_p * d * f2 * np.sqrt(prof.T) * dudy)) <= 1e-4 * np.max(prof.s)
    # integrated energy balance: production - dissipation = net flux in through the boundaries
    net = simpson(prof.production - prof.dissipation, x=prof.y)
    flux_in = prof.q[0] - prof.q[-1]
    assert abs(net + flux_in) <= tol * simpson(prof.production, x=prof.y)
    # Gamma = rho_p f3 T^3/2 / L, dimensionally
    f3 = np.asarray(theory.f3(prof.nu, e_n, mu_p))
    assert np.allclose(prof.dissipation, rho_p * f3 * prof.T**1.5 / prof.L, rtol=1e-9, atol=1e-12 * prof.dissipation.max())
    assert np.all(np.isfinite(prof.u)) and np.all(prof.T > 0)




@pytest.fixture
def check_identities() -> Callable[..., None]:
    return _check_identities


@pytest.fixture
def tail_integral() -> Callable[[np.ndarray, np.ndarray], np.ndarray]:
    return _tail
