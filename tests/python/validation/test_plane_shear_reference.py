"""Reference helpers of the plane-shear validation and the sweep, against hand computation.

No OpenFOAM here: the numbers are worked out by hand from the definitions
I = gammaDot d / sqrt(P/rho_p), U_w = I H sqrt(P/rho_p)/d, nu_eff = mu P/(rho gammaDot).
"""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ektfoam.validation import plane_shear as ps
from ektfoam.studies.sweep import target_inertial_numbers


def test_inertial_number_by_hand():
    # gammaDot = 100 1/s, d = 1 mm, P = 600 Pa, rho_p = 2500: sqrt(600/2500) = sqrt(0.24)
    # = 0.48989794855663563, I = 0.1/0.48989794855663563 = 0.20412414523193154
    assert ps.inertial_number(100.0, 1e-3, 600.0, 2500.0) == pytest.approx(0.20412414523193154, rel=1e-15)
    # the sign of the shear rate does not matter
    assert ps.inertial_number(-100.0, 1e-3, 600.0, 2500.0) == ps.inertial_number(100.0, 1e-3, 600.0, 2500.0)


def test_wall_speed_by_hand():
    # I = 0.2, H = 40 mm: U_w = 0.2 * 0.04 * 0.48989794855663563 / 1e-3 = 3.919183588453085 m/s
    assert ps.wall_speed(0.2, 0.04, 1e-3, 600.0, 2500.0) == pytest.approx(3.919183588453085, rel=1e-15)
    # I = 1e-3, H = 20 d = 20 mm, P = 100 Pa: sqrt(0.04) = 0.2 -> U_w = 1e-3 * 0.02 * 0.2 / 1e-3 = 4e-3
    assert ps.wall_speed(1e-3, 0.02, 1e-3, 100.0, 2500.0) == pytest.approx(4e-3, rel=1e-15)
    assert ps.wall_speed(0.0, 0.04, 1e-3, 600.0, 2500.0) == 0.0


@settings(max_examples=200, deadline=None)
@given(
    I=st.floats(1e-6, 10.0),
    H=st.floats(1e-3, 1.0),
    d=st.floats(1e-5, 1e-2),
    P=st.floats(1.0, 1e5),
    rho_p=st.floats(100.0, 2e4),
)
def test_wall_speed_inverts_inertial_number(I, H, d, P, rho_p):
    U = ps.wall_speed(I, H, d, P, rho_p)
    assert ps.inertial_number(U / H, d, P, rho_p) == pytest.approx(I, rel=1e-13)


def test_kinematic_pressure_form_of_I():
    # NOTES: with p_k = P/rho, I = gammaDot d sqrt(rho_p/(rho p_k)); the setup uses P = rho p_k
    s = ps.ShearSetup(case=Path("."), model="granularMuI", H=0.04, U_w=4.0, p_kinematic=0.4,
                      d=1e-3, rho_p=2500.0, rho=1500.0)
    assert s.pressure == pytest.approx(600.0, rel=1e-15)
    assert s.shear_rate == pytest.approx(100.0, rel=1e-15)
    assert s.I == pytest.approx(100.0 * 1e-3 * math.sqrt(2500.0 / (1500.0 * 0.4)), rel=1e-14)


def test_setup_without_grain_data_has_no_I():
    s = ps.ShearSetup(case=Path("."), model="Newtonian", H=0.04, U_w=4.0, p_kinematic=0.4)
    assert math.isnan(s.I)


def test_effective_viscosity_and_viscous_time_by_hand():
    # mu = 0.5, P = 600 Pa, rho = 1500, gammaDot = 100: nu = 300/150000 = 2e-3 m2/s
    assert ps.effective_viscosity(0.5, 600.0, 1500.0, 100.0) == pytest.approx(2e-3, rel=1e-15)
    # H = 40 mm: H^2/nu = 1.6e-3/2e-3 = 0.8 s
    assert ps.viscous_time(0.04, 2e-3) == pytest.approx(0.8, rel=1e-15)


@pytest.mark.parametrize("bad", [
    dict(shear_rate=1.0, d=1e-3, pressure=0.0, rho_p=2500.0),
    dict(shear_rate=1.0, d=1e-3, pressure=-5.0, rho_p=2500.0),
    dict(shear_rate=1.0, d=0.0, pressure=600.0, rho_p=2500.0),
])
def test_inertial_number_rejects_bad_input(bad):
    with pytest.raises(ValueError, match="inertial_number"):
        ps.inertial_number(**bad)


def test_wall_speed_rejects_bad_input():
    with pytest.raises(ValueError, match="wall_speed"):
        ps.wall_speed(-1e-3, 0.04, 1e-3, 600.0, 2500.0)
    with pytest.raises(ValueError, match="wall_speed"):
        ps.wall_speed(1e-3, 0.0, 1e-3, 600.0, 2500.0)


def test_target_inertial_numbers():
    I = target_inertial_numbers(10, 1e-3, 0.5)
    assert I.size == 10
    assert I[0] == pytest.approx(1e-3, rel=1e-14) and I[-1] == pytest.approx(0.5, rel=1e-14)
    ratios = I[1:] / I[:-1]
    # even log spacing: ratio (0.5/1e-3)^(1/9) = 500^(1/9)
    assert np.allclose(ratios, 500.0 ** (1 / 9), rtol=1e-13)
    assert target_inertial_numbers(1, 0.1, 0.5).tolist() == [0.1]
    with pytest.raises(ValueError, match="speeds"):
        target_inertial_numbers(0, 1e-3, 0.5)
    with pytest.raises(ValueError, match="I-min"):
        target_inertial_numbers(3, 0.5, 1e-3)


# --------------------------------------------------------------------------- compare() on synthetic runs
def _synthetic(mu_wall: float, ux_noise: float = 0.0, p_dev: float = 0.0):
    """A 20-cell simple-shear 'result' built by hand: linear profile, uniform p, tau = mu p."""
    setup = ps.ShearSetup(case=Path("."), model="Newtonian", H=0.02, U_w=2.0, p_kinematic=0.4,
                          d=1e-3, rho_p=2500.0, rho=1500.0, nu_newtonian=2e-3)
    y = (np.arange(20) + 0.5) * 1e-3
    ux = setup.U_w * y / setup.H
    ux = ux + ux_noise * setup.U_w * np.cos(np.pi * y / setup.H)
    p = np.full(20, 0.4 * (1 + p_dev))
    tau = mu_wall * setup.p_kinematic
    result = ps.ShearResult(time="1", y=y, ux=ux, p=p, tau_top=tau, tau_bottom=tau, fields={},
                            missing=[], log=None, end_time=10.0)
    return setup, result


def test_compare_passes_on_the_exact_solution():
    # Newtonian reference: tau/p_k = nu (U_w/H) / p_k = 2e-3 * 100 / 0.4 = 0.5
    setup, result = _synthetic(0.5)
    ref = ps.reference(setup)
    assert ref.mu_at_setup == pytest.approx(0.5, rel=1e-15)
    checks = {c.quantity: c for c in ps.compare(setup, result, ref)}
    assert checks["tau_w/P top wall"].passed and checks["tau_w/P bottom wall"].passed
    assert checks["velocity profile RMS dev / U_w"].error < 1e-15
    assert checks["pressure p/rho (max dev)"].passed
    # no log: the convergence check cannot pass
    assert not checks["Ux final initial residual"].passed


def test_compare_fails_on_wrong_stress_profile_and_pressure():
    setup, result = _synthetic(0.5 * (1 + 2e-3), ux_noise=1e-3, p_dev=1e-5)
    checks = {c.quantity: c for c in ps.compare(setup, result, ps.reference(setup))}
    assert checks["tau_w/P top wall"].error == pytest.approx(2e-3, rel=1e-9)
    assert not checks["tau_w/P top wall"].passed
    # RMS of 1e-3 cos(pi y/H) over the cell centres is 1e-3/sqrt(2)
    assert checks["velocity profile RMS dev / U_w"].error == pytest.approx(1e-3 / math.sqrt(2), rel=1e-3)
    assert not checks["velocity profile RMS dev / U_w"].passed
    assert not checks["pressure p/rho (max dev)"].passed


def test_granular_compare_reports_missing_fields():
    setup, result = _synthetic(0.5)
    setup.model, setup.law = "granularMuI", "EKTtable"
    setup.coeffs = {"e_n": 0.7, "mu_p": 0.5}
    ref = ps.reference(setup)
    checks = {c.quantity: c for c in ps.compare(setup, result, ref)}
    assert not checks["alpha field vs nu(I) (max err)"].passed
    assert "writeFields" in checks["alpha field vs nu(I) (max err)"].note


def test_reference_rejects_unknown_law():
    setup, _ = _synthetic(0.5)
    setup.model, setup.law = "granularMuI", "noSuchLaw"
    with pytest.raises(ValueError, match="noSuchLaw"):
        ps.reference(setup)


# --------------------------------------------------------------------------- approach to steady state
def _cells(N: int, H: float = 0.04) -> np.ndarray:
    return (np.arange(N) + 0.5) * H / N


@pytest.mark.parametrize("n", [1.0, 0.17, 0.02])
def test_relaxation_rate_continuum_limit(n):
    # fine cells, tiny step: the scheme's rate tends to the continuum pi^2 n nu/H^2, at second
    # order in the cell size (the finite-volume operators are second order)
    H, nu = 0.04, 2e-3
    physical, s50 = ps.relaxation_rate(_cells(50, H), 0.0, H, n, nu, 1e-7)
    _, s100 = ps.relaxation_rate(_cells(100, H), 0.0, H, n, nu, 1e-7)
    assert physical == pytest.approx(math.pi ** 2 * n * nu / H ** 2, rel=1e-15)
    assert s100 == pytest.approx(physical, rel=2e-2)
    e50, e100 = abs(s50 / physical - 1), abs(s100 / physical - 1)
    assert 3.0 < e50 / e100 < 5.0


@pytest.mark.parametrize("n", [1.0, 0.17])
def test_relaxation_rate_lagged_viscosity_limit(n):
    # fine cells, a finite step: implicit Euler with the viscosity lagged one step multiplies the
    # sin(pi y/H) mode by (1 + (1 - n) K)/(1 + K), K = pi^2 nu dt/H^2 (worked out by hand)
    H, nu, dt = 0.04, 2e-3, 0.05
    K = math.pi ** 2 * nu * dt / H ** 2
    expected = -math.log((1 + (1 - n) * K) / (1 + K)) / dt
    _, scheme = ps.relaxation_rate(_cells(200, H), 0.0, H, n, nu, dt)
    assert scheme == pytest.approx(expected, rel=1e-3)


def test_relaxation_rate_is_slower_with_lag_and_zero_on_a_plateau():
    H, nu = 0.04, 2e-3
    _, fine = ps.relaxation_rate(_cells(40, H), 0.0, H, 0.2, nu, 1e-6)
    _, coarse_step = ps.relaxation_rate(_cells(40, H), 0.0, H, 0.2, nu, 0.5)
    assert coarse_step < fine
    # n = 0 (mu constant, rate-independent stress): perturbations do not decay at all
    _, none = ps.relaxation_rate(_cells(40, H), 0.0, H, 0.0, nu, 0.01)
    assert abs(none) < 1e-9


def test_measured_rate_of_a_synthetic_log():
    from ektfoam.cases.read import LogSummary

    t = np.arange(1, 2001) * 0.01
    r = np.where(t < 2, 0.5, 1e-3 * np.exp(-1.7 * (t - 2)))
    log = LogSummary(path=Path("log"), last_time=t[-1], final_residuals={"Ux": r[-1]}, times=t,
                     residuals={"Ux": r})
    assert ps.measured_rate(log) == pytest.approx(1.7, rel=1e-9)
    # no tail spanning two decades: no rate
    flat = LogSummary(path=Path("log"), last_time=1.0, final_residuals={}, times=t[:30],
                      residuals={"Ux": np.full(30, 1e-5)})
    assert math.isnan(ps.measured_rate(flat))
