"""The channel cross-section reference (ektfoam.validation.cross_section) against an analytic
Newtonian duct solution, the 2D Bagnold limit, the exact discrete momentum balance and the
sidewall scaling of Jop, Forterre & Pouliquen (2005)."""
from __future__ import annotations

import math

import numpy as np
import pytest

from ektfoam.laws import JopForterrePouliquen
from ektfoam.validation import bagnold
from ektfoam.validation.cross_section import Regularisation, solve_cross_section, wall_forces
from ektfoam.validation.sidewall_chute import centre_column, exponential_tail, flowing_depth

JOP = JopForterrePouliquen(math.tan(math.radians(20.9)), math.tan(math.radians(32.76)), 0.279)
GLASS = dict(d=5.3e-4, rho_p=2500.0, rho=1500.0)
CAP = Regularisation(nuMax=1.0, nuMin=1e-7, pMin=1.0)


def duct(y, z, W, H, theta, nu, g=9.81, terms=401):
    """Newtonian u(y, z): u = 0 on y = 0, W and z = 0, du/dz = 0 at z = H (Fourier series in y)."""
    f = g * math.sin(math.radians(theta)) / nu
    u = 0.0
    for n in range(1, terms + 1, 2):
        k = n * math.pi / W
        u += 4 * f / (W * k**3) * np.sin(k * y) * (1 - np.cosh(k * (H - z)) / np.cosh(k * H))
    return u


@pytest.fixture(scope="module")
def glass_channel():
    return solve_cross_section(JOP, 25.0, 0.04, 0.02, reg=CAP, ny=32, **GLASS)


def test_newtonian_duct_matches_fourier_series_at_second_order():
    # nuMin = nuMax: the viscosity is uniform, the problem is Poisson's; the series is exact.
    nu, W, H = 1e-2, 0.04, 0.02
    reg = Regularisation(nuMax=nu, nuMin=nu * (1 - 1e-12), pMin=1.0)
    errors = []
    for ny in (16, 32):
        s = solve_cross_section(JOP, 25.0, W, H, reg=reg, ny=ny, **GLASS)
        Y, Z = np.meshgrid(s.y, s.z)
        exact = duct(Y, Z, W, H, 25.0, nu)
        errors.append(float(np.max(np.abs(s.u - exact)) / exact.max()))
    assert errors[1] < 2e-3
    assert errors[0] / errors[1] == pytest.approx(4.0, rel=0.15)  # second order


def test_wide_channel_centre_is_the_2d_bagnold_profile():
    # W = 20 H: the centre does not feel the walls. Bagnold at the cell centres, I_theta by hand.
    t = math.tan(math.radians(25))
    I = 0.279 * (t - JOP.mu_s) / (JOP.mu_2 - t)
    s = solve_cross_section(JOP, 25.0, 0.4, 0.02, reg=CAP, ny=80, nz=16, **GLASS)
    uc = centre_column(s.u)
    ub = bagnold.bagnold_velocity(s.z, 0.02, 25.0, I, 5.3e-4, 0.6)
    assert np.max(np.abs(uc - ub)) / ub.max() < 2e-3


def test_momentum_balance_is_exact_and_sidewalls_carry_a_third(glass_channel):
    # exact on the converged discrete solution; the Picard iteration stops when u changes by
    # less than 1e-9 of its maximum, leaving cell residuals ~1e-5 of the body force
    base, side, gravity = wall_forces(glass_channel)
    assert (base + side) / gravity == pytest.approx(1.0, abs=1e-5)
    assert side / gravity == pytest.approx(1 / 3, abs=0.02)
    assert glass_channel.residual < 1e-3


def test_solution_is_symmetric_and_falls_towards_the_walls(glass_channel):
    u = glass_channel.u
    assert np.max(np.abs(u - u[:, ::-1])) < 1e-9 * u.max()
    top = u[-1][: u.shape[1] // 2]
    assert np.all(np.diff(top) > 0)


def test_flowing_depth_scales_with_the_gap():
    # Jop et al. (2005): at a given angle the sidewalls set the flowing thickness, h ~ W.
    h = []
    for W, H in ((0.02, 0.01), (0.04, 0.02)):
        s = solve_cross_section(JOP, 25.0, W, H, reg=CAP, ny=int(W / 1e-3), **GLASS)
        h.append(flowing_depth(s.z, centre_column(s.u), H) / W)
    assert h[0] == pytest.approx(h[1], rel=0.05)


def test_tail_below_the_flowing_layer_is_about_exponential(glass_channel):
    lam, one_minus_r2, n = exponential_tail(glass_channel.z, centre_column(glass_channel.u), 0.02)
    assert n >= 4 and one_minus_r2 < 0.1
    assert 1 < lam / 5.3e-4 < 10


def test_helpers_on_known_profiles():
    z = np.linspace(0.05, 0.95, 19)
    u = np.exp((z - 0.95) / 0.1)
    # depth below the surface H = 1 (the top value is at the top cell centre, 0.95)
    assert flowing_depth(z, u, 1.0, math.exp(-3)) == pytest.approx(0.35, rel=1e-12)
    lam, one_minus_r2, _ = exponential_tail(z, u, 1.0)
    assert lam == pytest.approx(0.1, rel=1e-12) and one_minus_r2 < 1e-12


@pytest.mark.parametrize(
    "kwargs, match",
    [
        (dict(W=0.0), "W = 0.0"),
        (dict(theta_deg=95.0), "theta = 95.0"),
        (dict(ny=2), "at least 4"),
        (dict(ny=9), "ny even"),
        (dict(reg=Regularisation(1e-3, 1e-2, 1.0)), "nuMax"),
    ],
)
def test_bad_input_is_refused(kwargs, match):
    args = dict(law=JOP, theta_deg=25.0, W=0.04, H=0.02, reg=CAP, ny=8, **GLASS)
    args.update(kwargs)
    with pytest.raises(ValueError, match=match):
        solve_cross_section(**args)
