"""The analytic inclined-plane references (ektfoam.validation.bagnold) against identities,
hand computation and an independent forward evaluation of the EKT curve."""
from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import quad
from scipy.optimize import brentq

from ektfoam.validation import bagnold as b


def jfp(I, mu_s=0.38, mu_2=0.64, I_0=0.279):
    return mu_s + (mu_2 - mu_s) / (I_0 / np.asarray(I, float) + 1)


# --- Bagnold profile -------------------------------------------------------------------------

def test_hand_value():
    # h = 4, z = 3: h^1.5 - (h - z)^1.5 = 8 - 1 = 7; prefactor (2/3) I sqrt(phi g cos) / d
    # with I = 0.3, phi = 0.5, g = 2, theta = 60 deg (cos = 1/2), d = 0.5: (2/3)(0.3)(0.5... )
    A = 2 / 3 * 0.3 * math.sqrt(0.5 * 2 * 0.5) / 0.5
    assert b.bagnold_velocity(3.0, 4.0, 60.0, 0.3, 0.5, 0.5, g=2.0) == pytest.approx(7 * A, rel=1e-14)
    assert b.bagnold_surface_velocity(4.0, 60.0, 0.3, 0.5, 0.5, g=2.0) == pytest.approx(8 * A, rel=1e-14)
    assert float(b.bagnold_velocity(0.0, 4.0, 60.0, 0.3, 0.5, 0.5, g=2.0)) == 0.0


@pytest.mark.parametrize("theta", [22.0, 25.0, 29.0])
def test_depth_average_is_three_fifths_of_surface(theta):
    h, I, d, phi = 0.02, 0.2, 1e-3, 0.56
    mean = quad(lambda z: float(b.bagnold_velocity(z, h, theta, I, d, phi)), 0, h, epsabs=0, epsrel=1e-13)[0] / h
    us = b.bagnold_surface_velocity(h, theta, I, d, phi)
    assert mean == pytest.approx(0.6 * us, rel=1e-12)
    assert b.bagnold_mean_velocity(h, theta, I, d, phi) == pytest.approx(0.6 * us, rel=1e-15)


def test_inertial_number_is_uniform_and_stress_balances():
    # I recomputed from du/dz and the hydrostatic pressure is I_theta at every depth, and
    # mu(I_theta) p equals the weight of the layer above: rho g sin(theta)(h - z).
    theta, h, d, rho_p, rho, g = 25.0, 0.02, 1e-3, 2500.0, 1400.0, 9.81
    t = math.tan(math.radians(theta))
    I_theta = b.inertial_number(jfp, theta, 0.38, 0.64)
    z = np.linspace(0.0, 0.95 * h, 12)
    eps = 1e-7 * h
    dudz = (b.bagnold_velocity(z + eps, h, theta, I_theta, d, rho / rho_p, g)
            - b.bagnold_velocity(z - eps * (z > 0), h, theta, I_theta, d, rho / rho_p, g)) / (eps * (1 + (z > 0)))
    np.testing.assert_allclose(dudz, b.bagnold_shear_rate(z, h, theta, I_theta, d, rho / rho_p, g), rtol=1e-6)
    p = b.hydrostatic_pressure(z, h, theta, rho, g)
    np.testing.assert_allclose(dudz * d / np.sqrt(p / rho_p), I_theta, rtol=1e-6)
    np.testing.assert_allclose(jfp(I_theta) * p, rho * g * math.sin(math.radians(theta)) * (h - z), rtol=1e-12)
    assert jfp(I_theta) == pytest.approx(t, rel=1e-12)


def test_profile_rejects_points_outside_layer():
    with pytest.raises(ValueError, match="z must lie"):
        b.bagnold_velocity([0.0, 1.1], 1.0, 25.0, 0.2, 1e-3, 0.6)
    with pytest.raises(ValueError, match="theta"):
        b.bagnold_velocity(0.5, 1.0, 95.0, 0.2, 1e-3, 0.6)
    with pytest.raises(ValueError, match="d = "):
        b.bagnold_velocity(0.5, 1.0, 25.0, 0.2, 0.0, 0.6)


# --- inertial number at the angle --------------------------------------------------------------

@pytest.mark.parametrize("theta", [21.5, 25.0, 30.0, 32.0])
def test_inertial_number_matches_jfp_closed_form(theta):
    t = math.tan(math.radians(theta))
    exact = 0.279 * (t - 0.38) / (0.64 - t)   # inverse of mu(I) = mu_s + dmu/(I_0/I + 1)
    assert b.inertial_number(jfp, theta, 0.38, 0.64) == pytest.approx(exact, rel=1e-11)


@pytest.mark.parametrize("theta", [15.0, 20.8, 32.7, 40.0])
def test_no_steady_flow_outside_friction_range(theta):
    # atan(0.38) = 20.8 deg, atan(0.64) = 32.6 deg
    with pytest.raises(ValueError, match="no steady uniform flow"):
        b.inertial_number(jfp, theta, 0.38, 0.64)


def _ekt_forward(e_n, mu_p):
    """Independent forward EKT map nu -> (I, mu) written from docs/theory.md (not model.py)."""
    nu_s = 0.58 + (0.636 - 0.58) * math.exp(-4.5 * mu_p)
    e = e_n - 1.5 * mu_p * math.exp(-3 * mu_p)
    J = (1 + e_n) / 2 + math.pi / 4 * (3 * e_n - 1) * (1 + e_n) ** 2 / (24 - (1 - e_n) * (11 - e_n))
    R = 15 * (1 - e * e) / (2 * J)
    K = 4 * J / (5 * math.sqrt(math.pi) * (1 + e_n))

    def g0(nu):
        f = (nu_s - nu) * (nu + nu_s - 0.8) / (nu_s - 0.4) ** 2
        return f * (2 - nu) / (2 * (1 - nu) ** 3) + (1 - f) * 2 / (nu_s - nu)

    def Ls(nu):
        return R ** -0.5 * (1 + 26 * (1 - e) / 15 * (nu - 0.49) / (0.64 - nu)) ** 1.5

    def I(nu):
        return (2 * (1 + e_n) * nu * nu * g0(nu)) ** -0.5 * (R / Ls(nu)) ** (1 / 3)

    def mu(nu):
        return K * R ** (1 / 3) * Ls(nu) ** (-1 / 3)

    return nu_s, I, mu


@pytest.mark.parametrize("mu_p,theta", [(0.5, 22.0), (0.5, 25.0), (0.5, 30.0), (0.0, 15.0), (0.0, 25.0)])
def test_inertial_number_ekt_against_independent_forward_map(mu_p, theta):
    pytest.importorskip("ektfoam.model")
    from ektfoam.model import EKT

    nu_s, I, mu = _ekt_forward(0.7, mu_p)
    t = math.tan(math.radians(theta))
    nu = brentq(lambda n: mu(n) - t, 0.49 + 1e-12, nu_s - 1e-13, xtol=1e-16, rtol=1e-15)
    m = EKT(0.7, mu_p)
    I_theta = b.inertial_number(m, theta)
    assert I_theta == pytest.approx(I(nu), rel=1e-8)
    assert float(m.mu(I_theta)) == pytest.approx(t, rel=1e-12)


def test_angle_range_of_ekt():
    pytest.importorskip("ektfoam.model")
    from ektfoam.model import EKT

    lo, hi = b.angle_range(EKT(0.7, 0.5))
    assert lo == pytest.approx(math.degrees(math.atan(0.3882)), abs=0.01)   # NOTES: mu_s = 0.3882
    assert 21.0 < lo < 21.5 and 31.0 < hi < 31.5


# --- Nusselt film --------------------------------------------------------------------------------

def test_nusselt_film_identities():
    h, theta, nu, g = 0.02, 25.0, 8e-4, 9.81
    s = g * math.sin(math.radians(theta))
    z = np.linspace(0, h, 9)
    u = b.nusselt_velocity(z, h, theta, nu, g)
    assert u[0] == 0.0
    # nu u'' = -g sin(theta) (exact for a parabola with central differences), u'(h) = 0
    dz = z[1] - z[0]
    np.testing.assert_allclose(nu * (u[2:] - 2 * u[1:-1] + u[:-2]) / dz ** 2, -s, rtol=1e-9)
    assert (u[-1] - u[-2]) / dz == pytest.approx(s * dz / (2 * nu), rel=1e-9)
    mean = quad(lambda zz: float(b.nusselt_velocity(zz, h, theta, nu, g)), 0, h, epsrel=1e-13)[0] / h
    assert mean == pytest.approx(2 / 3 * u[-1], rel=1e-12)
    assert b.nusselt_mean_velocity(h, theta, nu, g) == pytest.approx(mean, rel=1e-12)
