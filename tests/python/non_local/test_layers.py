"""Steady non-local layers: balances, limits, convergence (issue 12, 'Done when' items 1-2).

Reference facts, none taken from the solver: the momentum balance (integrated here by
quadrature of the returned nu), the constitutive relations of Table I, the energy balance
integrated over the layer, the local Bagnold profile in thick layers, and homogeneous simple
shear (the seed's local theory) in a Couette cell whose walls exchange no energy.
"""
from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import simpson

from ektfoam import EKT
from ektfoam.non_local import Grains, JohnsonJackson, NoSlipAdiabatic, couette, incline, incline_continued

G = 9.81


CASES = [
    # e_n, mu_p, d, theta, h/d, base
    (0.7, 0.5, 1e-3, 25.0, 30.0, JohnsonJackson(1.0, 0.7)),
    (0.7, 0.5, 1e-3, 28.0, 8.0, JohnsonJackson(0.5, 0.6)),
    (0.9, 0.5, 5e-4, 25.0, 20.0, JohnsonJackson(1.0, 0.9)),
    (0.7, 0.0, 2e-3, 10.0, 15.0, NoSlipAdiabatic()),
    (0.5, 0.2, 1e-3, 22.0, 12.0, NoSlipAdiabatic()),
]


@pytest.mark.parametrize("e_n,mu_p,d,theta,hd,base", CASES)
def test_incline_balances(e_n, mu_p, d, theta, hd, base, check_identities) -> None:
    g = Grains(e_n, mu_p, d, 2500.0)
    prof = incline(g, theta, hd * d, base)
    check_identities(prof)


def test_incline_constant_density_balances(check_identities) -> None:
    g = Grains(0.7, 0.5, 1e-3, 2500.0)
    prof = incline(g, 26.0, 0.02, JohnsonJackson(1.0, 0.7), density="constant", rho=1450.0)
    check_identities(prof)
    # p = rho g cos(theta) (h - y) exactly
    assert np.allclose(prof.p, 1450.0 * G * math.cos(math.radians(26)) * (0.02 - prof.y), rtol=1e-7, atol=1e-9)


def test_thick_layer_is_bagnold_away_from_boundaries() -> None:
    """h = 100 d and 200 d: interior shear rate and nu converge to the local state of the same material."""
    g = Grains(0.7, 0.5, 1e-3, 2500.0)
    theta = 25.0
    mu = math.tan(math.radians(theta))
    nu_t = g.local_volume_fraction(mu)
    I_t = float(g.local.inertial_number(nu_t))
    errs = []
    for hd in (100.0, 200.0):
        h = hd * g.d
        prof = incline(g, theta, h, NoSlipAdiabatic())
        inner = (prof.y > 15 * g.d) & (prof.y < h - 15 * g.d)
        gd_loc = I_t * np.sqrt(nu_t * G * math.cos(math.radians(theta)) * (h - prof.y[inner])) / g.d
        err_gd = np.max(np.abs(prof.gamma_dot[inner] / gd_loc - 1))
        err_nu = np.max(np.abs(prof.nu[inner] / nu_t - 1))
        errs.append((err_gd, err_nu))
        # stated tolerance: 0.5 % in the shear rate, 1e-3 in nu, 15 d from either boundary
        assert err_gd < 5e-3 and err_nu < 1e-3
    # the departure is confined to the boundary layers: it does not grow with the depth
    assert errs[1][0] <= errs[0][0] * 1.05


def test_node_convergence() -> None:
    """Tightening solve_bvp's tolerance (more nodes) converges the surface speed (4th-order collocation)."""
    g = Grains(0.7, 0.5, 1e-3, 2500.0)
    res = {}
    for tol in (1e-4, 1e-6, 1e-8):
        p = incline(g, 26.0, 0.01, JohnsonJackson(1.0, 0.7), tol=tol)
        res[tol] = (p.u_surface, p.diagnostics["nodes"])
    ref = res[1e-8][0]
    assert res[1e-8][1] > res[1e-4][1]
    assert abs(res[1e-6][0] / ref - 1) < 1e-6
    assert abs(res[1e-6][0] / ref - 1) <= abs(res[1e-4][0] / ref - 1) + 1e-12


def test_couette_adiabatic_walls_are_homogeneous_shear() -> None:
    """No energy through the walls and no slip: uniform shear at the seed's local mu(I), nu(I)."""
    g = Grains(0.7, 0.5, 1e-3, 2500.0)
    H, U, pw = 0.02, 0.5, 100.0
    prof = couette(g, H, U, pw, NoSlipAdiabatic())
    gd = U / H
    I = gd * g.d / math.sqrt(pw / g.rho_p)
    m = EKT(0.7, 0.5)
    assert np.allclose(prof.gamma_dot, gd, rtol=1e-6)
    assert np.allclose(prof.s / prof.p, float(m.mu(I)), rtol=1e-6)
    assert np.allclose(prof.nu, float(m.volume_fraction(I)), rtol=1e-6)


def test_couette_bumpy_walls_boundary_layers() -> None:
    g = Grains(0.7, 0.5, 1e-3, 2500.0)
    H, U, pw = 0.03, 1.0, 100.0
    wall = JohnsonJackson(0.2, 0.9)  # slippery, little dissipation: walls feed agitation
    prof = couette(g, H, U, pw, wall)
    mid = np.argmin(np.abs(prof.y - H / 2))
    assert prof.T[0] > prof.T[mid] and prof.T[-1] > prof.T[mid]  # agitated boundary layers
    assert prof.nu[0] < prof.nu[mid]
    # symmetric walls: T symmetric, u antisymmetric about the midplane
    Tm = np.interp(H - prof.y, prof.y, prof.T)
    assert np.max(np.abs(Tm / prof.T - 1)) < 1e-5
    um = U - np.interp(H - prof.y, prof.y, prof.u)
    assert np.max(np.abs(um - prof.u)) < 1e-5 * U
    # uniform shear stress, momentum balance with no gravity: p uniform
    assert np.allclose(prof.p, pw, rtol=1e-7)
    net = simpson(prof.production - prof.dissipation, x=prof.y)
    assert abs(net + (prof.q[0] - prof.q[-1])) < 1e-6 * simpson(prof.production, x=prof.y)


def test_couette_with_normal_gravity(tail_integral) -> None:
    g = Grains(0.7, 0.5, 1e-3, 2500.0)
    H, U, pw = 0.02, 1.0, 500.0  # the weight of the layer (~270 Pa) is comparable with the wall pressure
    prof = couette(g, H, U, pw, JohnsonJackson(1.0, 0.7), g_normal=G)
    p_ref = pw + g.rho_p * G * tail_integral(prof.y, prof.nu)
    assert np.max(np.abs(prof.p - p_ref)) < 1e-6 * prof.p.max()
    assert prof.p[0] > prof.p[-1]
    assert np.ptp(prof.s) < 1e-9 * prof.s.max()


def test_continuation_reaches_a_slippery_base(check_identities) -> None:
    g = Grains(0.7, 0.5, 1e-3, 2500.0)
    prof = incline_continued(g, 26.0, 0.05, JohnsonJackson(0.1, 0.7))
    assert prof.u[0] > 0.1 * prof.u_surface  # large slip on a slippery base
    check_identities(prof)
