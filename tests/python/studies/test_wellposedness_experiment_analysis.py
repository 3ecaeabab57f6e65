"""The analysis side of the well-posedness experiment (no solver run; no OpenFOAM needed).

The short-wave growth factor is checked against an independent construction: the
generalised eigenvalue problem of the incompressible mu(I) equations linearised around
simple shear, built here from the stress tensor (tau = 2 eta D, eta = mu(I) p / gammaDot),
not from the closed form. Its sign is checked against Barker et al. (2015)'s C, computed by
ektfoam.wellposedness. The perturbation fields are checked for the identities they must
satisfy (continuity, wall conditions), the mode analysis and the rate fit on synthetic
fields whose answer is known by construction, the base state against the Bagnold formulas
worked by hand.
"""
from __future__ import annotations

import math
import shutil
from pathlib import Path

import numpy as np
import pytest
import scipy.linalg
from scipy.optimize import brentq

from ektfoam import EKT
from ektfoam.cli import main as ektfoam_main
from ektfoam.studies import wellposedness as wpe
from ektfoam.wellposedness import criterion, growth_factor, regularisation, second_order_estimate, short_wave_growth

TUTORIAL = Path(__file__).resolve().parents[3] / "tutorials" / "wellPosedness"


def linearised_rates(mu: float, n: float, phi: float, k: float = 1e3) -> np.ndarray:
    """Eigen-rates sigma/(nu k^2) of the frozen-coefficient short-wave problem.

    Unknowns (u_x, u_y, p) of a plane wave exp(i k.x + sigma t) on simple shear
    U = (gamma0 y, 0): rho sigma u = -i k p + i k.dtau, k.u = 0, with
    dtau = 2 eta dD + 2 D0 deta, deta = eta_g dgamma + eta_p dp, dgamma = 2 D0:dD / gamma0,
    eta_g = eta (n - 1)/gamma0, eta_p = eta (1 - n/2)/p0 (from eta = mu(I) p/gamma,
    I ~ gamma/sqrt(p)). Arbitrary gamma0, p0, rho: the result must not depend on them.
    """
    g0, p0, rho = 1.7, 2.3, 0.9
    eta = mu * p0 / g0
    eta_g = eta * (n - 1.0) / g0
    eta_p = eta * (1.0 - 0.5 * n) / p0
    D0 = np.array([[0.0, 0.5 * g0], [0.5 * g0, 0.0]])
    kv = k * np.array([math.cos(phi), math.sin(phi)])

    def residual(u: np.ndarray, p: complex) -> np.ndarray:
        dD = 0.5j * (np.outer(kv, u) + np.outer(u, kv))
        dgamma = 2.0 * np.sum(D0 * dD) / g0
        deta = eta_g * dgamma + eta_p * p
        dtau = 2.0 * eta * dD + 2.0 * D0 * deta
        return 1j * (kv @ dtau) - 1j * kv * p

    M = np.zeros((3, 3), complex)
    for j in range(3):
        e = np.zeros(3, complex)
        e[j] = 1.0
        M[:2, j] = residual(e[:2], e[2])
        M[2, j] = kv @ e[:2]
    B = np.diag([rho, rho, 0.0]).astype(complex)
    with np.errstate(invalid="ignore", divide="ignore"):
        w = scipy.linalg.eigvals(M, B) / (eta / rho * k * k)
    # B is singular (incompressibility): its infinite eigenvalues come out as inf or, after
    # round-off, as numbers of order 1/eps; the finite one is O(1)
    return w[np.isfinite(w) & (np.abs(w) < 1e6)]


@pytest.mark.parametrize("mu,n", [(0.3895, 0.0065), (0.39, 0.04), (0.1144, 0.0), (0.6, 0.3)])
@pytest.mark.parametrize("phi_deg", [3.0, 5.8, 30.0, 84.2, 100.0, 170.0])
def test_growth_factor_is_the_linearised_eigenvalue(mu, n, phi_deg):
    w = linearised_rates(mu, n, math.radians(phi_deg))
    assert w.size == 1 and abs(w[0].imag) < 1e-12
    s = math.sin(2.0 * math.radians(phi_deg))
    assert growth_factor(mu, n, s) == pytest.approx(w[0].real, rel=1e-10, abs=1e-13)


def test_short_wave_growth_positive_exactly_where_C_positive():
    for mu in np.linspace(0.02, 0.9, 23):
        for n in np.linspace(0.0, 0.6, 25):
            lam, s = short_wave_growth(float(mu), float(n))
            C = float(criterion(mu, n))
            if abs(C) > 1e-9:
                assert (lam > 0) == (C > 0), (mu, n, lam, C)
            # the maximum over orientations is not below any sampled orientation
            grid = growth_factor(float(mu), float(n), np.linspace(-1, 1, 801))
            assert lam >= grid.max() - 1e-15
            assert -1.0 <= s <= 1.0


def test_short_wave_growth_on_the_neutral_curve_and_small_mu():
    # on C = 0, i.e. mu = 2 sqrt(n (1 - n)) / (1 - n/2), the best growth factor is zero
    for n in (0.001, 0.01, 0.05, 0.2):
        mu = 2.0 * math.sqrt(n * (1.0 - n)) / (1.0 - 0.5 * n)
        assert abs(float(criterion(mu, n))) < 1e-14
        assert abs(short_wave_growth(mu, n)[0]) < 1e-12
    # n = 0: lambda(s) = s (mu - s)/(1 - mu s), maximal near s = mu/2 with mu^2/4 (1 + O(mu^2))
    lam, s = short_wave_growth(0.01, 0.0)
    assert lam == pytest.approx(0.01 ** 2 / 4, rel=1e-4)
    assert s == pytest.approx(0.005, rel=1e-3)


def test_second_order_estimate_by_hand():
    mu, n = 0.3895, 0.0065
    kd, s, c = second_order_estimate(mu, n)
    lam = growth_factor(mu, n, s)
    a = (1 - n) * (1 - s * s) / (1 - mu * (1 - n / 2) * s)
    # the maximum of 4 q (lam - a q), q = sin^2(k dy/2), is at q = lam/(2a), value lam^2/a
    assert math.sin(kd / 2) ** 2 == pytest.approx(lam / (2 * a), rel=1e-12)
    assert c == pytest.approx(lam * lam / a, rel=1e-12)
    q = np.linspace(0, 1, 200001)
    assert c == pytest.approx(np.max(4 * q * (lam - a * q)), rel=1e-6)
    assert 20 < 2 * math.pi / kd < 30 and 0.15 < s < 0.25
    # a well-posed state has no growing discrete wave
    assert all(math.isnan(v) for v in second_order_estimate(0.39, 0.04))


def test_short_wave_growth_bad_input():
    with pytest.raises(ValueError, match="mu = 1.5"):
        short_wave_growth(1.5, 0.1)
    with pytest.raises(ValueError, match="n = -0.1"):
        short_wave_growth(0.3, -0.1)


def test_stream_function_perturbation_is_solenoidal_and_meets_the_walls():
    L, h = 0.08, 0.02
    x = np.linspace(0.0, L, 801)
    y = np.linspace(0.0, h, 401)
    X, Y = np.meshgrid(x, y)
    u, v = wpe.stream_function_perturbation(X, Y, L, h, (4, 2), seed=3)
    dudx = np.gradient(u, x, axis=1)
    dvdy = np.gradient(v, y, axis=0)
    inner = (slice(2, -2), slice(2, -2))
    assert np.max(np.abs(dudx + dvdy)[inner]) < 1e-3 * np.max(np.abs(dvdy))
    assert np.max(np.abs(u[0])) < 1e-12 and np.max(np.abs(v[0])) < 1e-12     # no slip at the bed
    assert np.max(np.abs(v[-1])) < 1e-9 * np.max(np.abs(v))                  # no flux at the lid
    np.testing.assert_allclose(u[:, 0], u[:, -1], atol=1e-12)                # periodic
    u2, _ = wpe.stream_function_perturbation(X, Y, L, h, (4, 2), seed=3)
    np.testing.assert_array_equal(u, u2)                                      # reproducible


def test_grid_noise_has_no_net_flux_through_any_section():
    nx, ny, dx, dy = 24, 10, 0.003, 0.002
    i, j = np.meshgrid(np.arange(nx), np.arange(ny))
    x, y = (i + 0.5) * dx, (j + 0.5) * dy
    u, v = wpe.grid_noise(x.ravel(), y.ravel(), nx, ny, dx, dy, seed=7)
    u, v = u.reshape(ny, nx), v.reshape(ny, nx)
    scale = np.sqrt(np.mean(u * u + v * v))
    # continuity with walls: no mean normal velocity in a row, no net flow rate in a column
    assert np.max(np.abs(v.mean(axis=1))) < 1e-13 * scale
    assert np.max(np.abs(u.sum(axis=0))) < 1e-12 * scale
    assert np.std(u) > 0 and np.std(v) > 0


def test_dominant_mode_of_a_plane_wave_packet():
    nx, ny, L, h = 128, 64, 0.08, 0.02
    dx, dy = L / nx, h / ny
    x = (np.arange(nx) + 0.5) * dx
    y = (np.arange(ny) + 0.5) * dy
    X, Y = np.meshgrid(x, y)
    kx, ky = 2 * math.pi * 2 / L, 2 * math.pi / (0.3 * h)
    env = np.exp(-((Y - 0.45 * h) / (0.2 * h)) ** 2)
    for sign in (1, -1):
        v = env * np.cos(kx * X + sign * ky * Y + 0.4) + 1e-3 * np.cos(2 * math.pi * 5 * X / L)
        m = wpe.dominant_mode(v, L, dy)
        assert m.p == 2
        assert m.kx == pytest.approx(kx)
        assert m.ky == pytest.approx(sign * ky, rel=0.02)
        assert m.s == pytest.approx(2 * kx * sign * ky / (kx ** 2 + ky ** 2), rel=0.03)
        assert m.y_centre == pytest.approx(0.45 * h, rel=0.03)
        assert m.wavelength_cells(dy) == pytest.approx(2 * math.pi / math.hypot(kx, ky) / dy, rel=0.02)
        assert m.energy_fraction > 0.99
    with pytest.raises(ValueError, match="no along-slope variation"):
        wpe.dominant_mode(np.outer(np.sin(y), np.ones(nx)), L, dy)


def test_growth_rate_of_an_exponential_after_a_transient():
    t = np.linspace(0.0, 0.05, 501)
    a = 1e-4 * np.exp(-400 * t) + 1e-7 * np.exp(80.0 * t)   # transient < 1e-5 of a in the window
    fit = wpe.growth_rate(t, a, window=0.2)
    assert fit.rate == pytest.approx(80.0, rel=1e-3)
    assert fit.residual < 1e-3 and fit.t_end == t[-1]
    assert fit.t_start == pytest.approx(0.04, abs=2e-4)
    assert wpe.growth_rate(t, 3.0 * np.exp(-12.5 * t)).rate == pytest.approx(-12.5, rel=1e-10)
    with pytest.raises(ValueError):
        wpe.growth_rate(t[:2], a[:2])
    with pytest.raises(ValueError, match="mode"):
        wpe.growth_rate(t, a, mode="mean")


def test_growth_rate_max_window_finds_the_linear_phase_of_a_saturating_growth():
    t = np.linspace(0.0, 0.03, 3001)
    lin = 1e-6 * np.exp(330.0 * t)
    a = lin / np.sqrt(1.0 + (lin / 1e-2) ** 2)          # saturates at 1e-2, from t = 0.028
    a = a + 1e-4 * np.exp(-400.0 * t)                    # early decaying transient
    fit = wpe.growth_rate(t, a, window=0.1, mode="max")
    assert fit.rate == pytest.approx(330.0, rel=0.02)
    assert fit.t_end < 0.027                              # before saturation
    assert wpe.growth_rate(t, a, window=0.1).rate < 0.5 * 330.0   # the last window has saturated
    # a decay that slows down: the steepest window is the last one
    b = np.exp(-200.0 * t) + 1e-3 * np.exp(-10.0 * t)
    assert wpe.growth_rate(t, b, window=0.1, mode="max").t_end == t[-1]


def _tutorial_copy(tmp_path: Path) -> Path:
    case = tmp_path / "case"
    shutil.copytree(TUTORIAL, case, ignore=shutil.ignore_patterns("0", "constant/derived", "log.*"))
    return case


@pytest.mark.parametrize("low_I", ["none", "BarkerGray"])
def test_setup_writes_the_bagnold_state_worked_by_hand(tmp_path, low_I):
    from ektfoam.cases.clone import set_entries
    from ektfoam.cases.read import dictionary

    case = _tutorial_copy(tmp_path)
    if low_I != "none":
        set_entries(case / "constant" / "transportProperties", {"granularMuICoeffs/lowIRegularisation": low_I})
    d = wpe.setup_case(case)
    theta, g, h, d_p, phi, ny, D = 21.28, 9.81, 0.02, 1e-3, 1400 / 2500, 32, 2.5
    ekt = EKT(0.7, 0.5)
    curve = regularisation(ekt) if low_I != "none" else ekt
    t = math.tan(math.radians(theta))
    I = math.exp(brentq(lambda s: float(curve.mu(math.exp(s))) - t, math.log(1e-6), math.log(0.5),
                        xtol=1e-14))
    assert d["I_theta"] == pytest.approx(I, rel=1e-9)
    c = math.cos(math.radians(theta))
    u_s = 2 / 3 * I * math.sqrt(phi * g * c) * h ** 1.5 / d_p
    nu_bed = t * d_p * math.sqrt(g * c * h / phi) / I
    assert d["uSurface"] == pytest.approx(u_s, rel=1e-12)
    assert d["nuBed"] == pytest.approx(nu_bed, rel=1e-12)
    assert d["dtTarget"] == pytest.approx(D * (h / ny) ** 2 / nu_bed, rel=1e-12)
    assert (d["C"] > 0) == (low_I == "none")
    written = dictionary(case / "constant" / "derived")
    assert written["nx"] == 4 * ny and written["ny"] == ny
    np.testing.assert_allclose(written["Su"], [g * math.sin(math.radians(theta)), 0, 0], rtol=1e-10)
    np.testing.assert_allclose(written["gNormal"], [0, -g * c, 0], rtol=1e-10)
    yc = written["pRefPoint"][1]
    assert written["pRefValue"] == pytest.approx(g * c * (h - yc), rel=1e-10)
    # the reference point is a cell centre
    assert (yc / (h / ny) - 0.5) == pytest.approx(round(yc / (h / ny) - 0.5), abs=1e-9)


@pytest.mark.parametrize("key,value,match", [
    ("ny", 2, "ny = 2"), ("theta", 95.0, "theta = 95"), ("amplitude", 0.5, "amplitude = 0.5"),
    ("stopAmplitude", 1e-5, "stopAmplitude"), ("modes", [4], "modes"),
])
def test_bad_experiment_entries_name_the_entry(tmp_path, key, value, match):
    from ektfoam.cases.clone import set_entries

    case = _tutorial_copy(tmp_path)
    set_entries(case / "constant" / "experiment", {key: value})
    with pytest.raises(ValueError, match=match):
        wpe.read_experiment(case)
    assert ektfoam_main(["wellposedness-experiment", "setup", str(case)]) == 1


def test_bad_low_I_value_is_an_error(tmp_path):
    from ektfoam.cases.clone import set_entries

    case = _tutorial_copy(tmp_path)
    set_entries(case / "constant" / "transportProperties", {"granularMuICoeffs/lowIRegularisation": "Barker"})
    with pytest.raises(ValueError, match="lowIRegularisation = 'Barker'; legal: none, BarkerGray"):
        wpe.read_material(case)


def test_cli_rejects_bad_resolutions(capsys):
    assert ektfoam_main(["wellposedness-experiment", "run", "--resolutions", "2", "--no-regularised"]) == 1
    assert "at least 4 cells" in capsys.readouterr().err
