"""Non-local closures of ektfoam.theory, checked against facts that do not come from them.

* Homogeneous simple shear (no gradients): production = dissipation solved here from f1..f3,
  L* and the p/T -> nu inversion must give EKT.mu(I) and EKT.volume_fraction(I) (Eqs. 7, 9,
  the seed's inverse mapping, computed by a different algorithm) to 1e-12.
* Garzo-Dufty conductivity: the finite-G form tends to the dense-limit form; values by hand.
"""
from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.optimize import brentq

from ektfoam import EKT, theory
from ektfoam.non_local import Grains

MATERIALS = [(0.7, 0.0), (0.7, 0.5), (0.9, 0.5), (0.5, 0.2), (0.95, 1.0)]


def _homogeneous_shear(e_n: float, mu_p: float, I: float) -> tuple[float, float]:
    """(mu, nu) of steady homogeneous shear at inertial number I from the non-local closures.

    Unknown r = gammaDot d / T^1/2. p/(rho_p T) = f1(nu) = r^2/I^2 gives nu; the energy
    balance s gammaDot = Gamma reads f2 r^2 = f3 / (L/d), i.e. r^2 (L/d) = R.
    """
    R = float(theory.dissipation_ratio(e_n, mu_p))

    def residual(lnr: float) -> float:
        r = math.exp(lnr)
        nu, _ = theory.volume_fraction_from_f1(r * r / (I * I), e_n, mu_p)
        ell = float(theory.correlation_length(nu, r, 1.0, 1.0, e_n, mu_p))
        return math.log(r * r * ell / R)

    lnr = brentq(residual, -60.0, 10.0, xtol=1e-15, rtol=1e-15, maxiter=500)
    r = math.exp(lnr)
    nu, _ = theory.volume_fraction_from_f1(r * r / (I * I), e_n, mu_p)
    f1 = float(theory.f1(nu, e_n, mu_p))
    f2 = float(theory.f2(nu, e_n, mu_p))
    return f2 * r / f1, float(nu)


@pytest.mark.parametrize("e_n,mu_p", MATERIALS)
@pytest.mark.parametrize("I", [1e-4, 1e-3, 1e-2, 0.05, 0.2, 0.5, 1.0])
def test_homogeneous_shear_is_the_local_theory(e_n: float, mu_p: float, I: float) -> None:
    m = EKT(e_n, mu_p)
    mu, nu = _homogeneous_shear(e_n, mu_p, I)
    assert mu == pytest.approx(float(m.mu(I)), rel=1e-12)
    assert nu == pytest.approx(float(m.volume_fraction(I)), rel=1e-12)


@pytest.mark.parametrize("e_n,mu_p", MATERIALS)
def test_net_source_vanishes_on_the_local_curve(e_n: float, mu_p: float) -> None:
    g = Grains(e_n, mu_p)
    m = g.local
    I = np.geomspace(1e-5, 1.5, 40)
    S = g.net_source(np.asarray(m.volume_fraction(I)), np.asarray(m.mu(I)))
    # S = mu^2/K^2 - R/ell: each term is O(R); zero to rounding
    assert np.max(np.abs(S)) < 1e-12 * g.R


@pytest.mark.parametrize("e_n,mu_p", MATERIALS)
def test_local_volume_fraction_inverts_mu(e_n: float, mu_p: float) -> None:
    g = Grains(e_n, mu_p)
    for I in (1e-3, 0.05, 0.3):
        mu = float(g.local.mu(I))
        if g.mu_s < mu < g.mu_inf:
            assert g.local_volume_fraction(mu) == pytest.approx(float(g.local.volume_fraction(I)), rel=1e-12)


def test_conductivity_dense_limit_by_hand() -> None:
    # e = 0.7: (1.7)/2 + (9 pi/8) (0.4)(1.7^2)/(9 + 4.9)
    by_hand = 0.85 + 9 * math.pi / 8 * 0.4 * 2.89 / 13.9
    assert float(theory.conductivity_coefficient(0.7)) == pytest.approx(by_hand, rel=1e-15)
    # finite-G form tends to it like 1/G
    for G in (1e3, 1e6, 1e9):
        M = float(theory.conductivity_coefficient(0.7, G))
        assert abs(M - by_hand) < 5.0 / G


def test_conductivity_dilute_limit() -> None:
    # G -> 0: nu G M -> (pi/16) 25 / ((1 + e)(9 + 7 e)) nu  (Boltzmann conductivity, finite)
    e, G = 0.7, 1e-8
    M = float(theory.conductivity_coefficient(e, G))
    assert M * G * G == pytest.approx(math.pi / 16 * 25 / (1.7 * 13.9), rel=1e-6)


@pytest.mark.parametrize("e_n,mu_p", MATERIALS)
def test_f4_is_nuG_times_constant(e_n: float, mu_p: float) -> None:
    nu = np.array([0.1, 0.3, 0.45, 0.52, 0.57])
    nu = nu[nu < float(theory.shear_rigidity(mu_p))]
    ratio = np.asarray(theory.f4(nu, e_n, mu_p)) / np.asarray(theory.f1(nu, e_n, mu_p))
    expect = 2 * float(theory.conductivity_coefficient(e_n)) / (math.sqrt(math.pi) * (1 + e_n))
    assert np.allclose(ratio, expect, rtol=1e-14, atol=0)


@pytest.mark.parametrize("mu_p", [0.0, 0.5])
def test_inversion_round_trip_and_ends(mu_p: float) -> None:
    nus = float(theory.shear_rigidity(mu_p))
    gap = np.geomspace(1e-300, nus * (1 - 1e-12), 400)
    y = np.asarray(theory.f1_from_gap(gap, 0.7, mu_p))
    nu, x = theory.volume_fraction_from_f1(y, 0.7, mu_p)
    assert np.max(np.abs(np.asarray(x) / gap - 1)) < 1e-13
    nu0, x0 = theory.volume_fraction_from_f1([0.0, np.inf], 0.7, mu_p)
    assert list(nu0) == [0.0, nus] and list(x0) == [nus, 0.0]
    # dilute asymptote, f1 ~ 2 (1 + e_n) nu^2
    tiny, _ = theory.volume_fraction_from_f1(1e-280, 0.7, mu_p)
    assert float(tiny) == pytest.approx(math.sqrt(1e-280 / 3.4), rel=1e-12)


@pytest.mark.parametrize("bad", [-1e-300, -1.0, float("nan")])
def test_inversion_refuses(bad: float) -> None:
    with pytest.raises(ValueError, match="f1"):
        theory.volume_fraction_from_f1(bad, 0.7, 0.5)


def test_dimensional_correlation_length_is_eq5() -> None:
    m = EKT(0.7, 0.5)
    # in simple shear at the local state L/d equals Eq. 8 (EKT.correlation_length)
    for I in (1e-3, 0.05, 0.3):
        nu = float(m.volume_fraction(I))
        r = float(m.shear_rate_ratio(nu))  # gammaDot d / T^1/2
        d, T = 2e-3, 3e-4
        gd = r * math.sqrt(T) / d
        L = float(theory.correlation_length(nu, gd, T, d, 0.7, 0.5))
        assert L / d == pytest.approx(float(m.correlation_length(nu)), rel=1e-13)
    assert float(theory.correlation_length(0.3, 5.0, 1e-4, 1e-3, 0.7, 0.5)) == 1e-3
    with pytest.raises(ValueError, match="d = "):
        theory.correlation_length(0.5, 1.0, 1.0, -1.0, 0.7, 0.5)


def test_volume_fraction_from_pressure() -> None:
    T = 2e-4
    p = 2500 * float(theory.f1(0.55, 0.7, 0.5)) * T
    assert float(theory.volume_fraction_from_pressure(p, T, 2500, 0.7, 0.5)) == pytest.approx(0.55, rel=1e-14)
    with pytest.raises(ValueError, match="p = "):
        theory.volume_fraction_from_pressure(-1.0, T, 2500, 0.7, 0.5)
