"""The deposit instruments (ektfoam.validation.deposit_rest) on synthetic fields worked out by hand.

A layer of grains on a structured grid: the weight of the grains above each cell, the depth
average of a lithostatic column (rho g h/2, exact on full cells), a viscous normal stress that
moves the vertical stress away from p, and checks that fail on a moving deposit or a negative
pressure. No OpenFOAM needed.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from foamlib import FoamFieldFile

from ektfoam.validation import deposit_rest as rest

RHO, G = 1500.0, 9.81
NX, NY, DX = 4, 6, 0.01


def _write(path: Path, cls: str, dims: list[int], value) -> None:
    path.write_text("")
    f = FoamFieldFile(path)
    f.header = {"version": 2.0, "format": "ascii", "class": cls, "object": path.name}
    f.dimensions = dims
    f.internal_field = value
    f.boundary_field = {}


def _case(tmp_path: Path, fill: int = 4) -> tuple[Path, np.ndarray]:
    """NX x NY cells of DX, grains in the lowest ``fill`` rows; constant/ files the readers need."""
    case = tmp_path / "c"
    for d in ("0", "constant", "system"):
        (case / d).mkdir(parents=True)
    xs, ys = np.meshgrid((np.arange(NX) + 0.5) * DX, (np.arange(NY) + 0.5) * DX)
    C = np.c_[xs.ravel(), ys.ravel(), np.full(NX * NY, 0.5 * DX)]
    _write(case / "0" / "C", "volVectorField", [0, 1, 0, 0, 0, 0, 0], C)
    (case / "constant" / "transportProperties").write_text(
        "FoamFile { version 2.0; format ascii; class dictionary; object transportProperties; }\n"
        "phases (granular air);\n"
        f"granular {{ transportModel granularMuI; rho {RHO}; granularMuICoeffs {{ law JopForterrePouliquen; "
        "mu_s 0.38; mu_2 0.64; I_0 0.279; }}\n"
        "air { transportModel Newtonian; nu 1.48e-05; rho 1; }\n"
    )
    (case / "constant" / "g").write_text(
        "FoamFile { version 2.0; format ascii; class uniformDimensionedVectorField; object g; }\n"
        "dimensions [0 1 -2 0 0 0 0];\nvalue (0 -9.81 0);\n"
    )
    return case, C


def _time(case: Path, time: str, alpha, U, p, nu) -> None:
    (case / time).mkdir()
    _write(case / time / rest.PHASE, "volScalarField", [0, 0, 0, 0, 0, 0, 0], np.asarray(alpha, float))
    _write(case / time / "U", "volVectorField", [0, 1, -1, 0, 0, 0, 0], np.asarray(U, float))
    _write(case / time / "p", "volScalarField", [1, -1, -2, 0, 0, 0, 0], np.asarray(p, float))
    _write(case / time / "nu1", "volScalarField", [0, 2, -1, 0, 0, 0, 0], np.asarray(nu, float))


def _layer(C: np.ndarray, fill: int):
    """alpha of a layer ``fill`` cells thick and its lithostatic pressure at the cell centres."""
    y = C[:, 1]
    alpha = (y < fill * DX).astype(float)
    p = np.where(alpha > 0, RHO * G * (fill * DX - y), 0.0)
    return alpha, p


def test_lithostatic_layer_at_rest(tmp_path):
    case, C = _case(tmp_path)
    alpha, p = _layer(C, 4)
    _time(case, "1", alpha, np.zeros((NX * NY, 3)), p, np.full(NX * NY, 10.0))
    s = rest.rest_state(case, "1")
    # by hand: 4 rows of grains, cells under > 2 cells of grains are the lowest two rows
    assert s.interior_cells == 4 * NX
    assert s.deep_cells == 2 * NX
    assert s.deep_nonpositive == 0
    assert s.deep_p_ratio == pytest.approx(1.0, rel=1e-12)
    assert s.deep_p_min == pytest.approx(RHO * G * 2.5 * DX)  # the second row's centre, 2.5 dx deep
    # depth average of (3.5, 2.5, 1.5, 0.5) rho g dx is 2 rho g dx = rho g h/2 with h = 4 dx
    assert s.columns == NX
    np.testing.assert_allclose(s.column_p_ratio, 1.0, rtol=1e-12)
    np.testing.assert_allclose(s.column_s_ratio, 1.0, rtol=1e-12)
    assert s.kinetic_energy == 0.0
    assert s.median_speed == 0.0


def test_column_pressure_is_measured_from_the_ambient_air(tmp_path):
    """A closed box (the slope release): the air's own pressure, different in every column
    (here 7 Pa times the column index, uniform in height), adds to the grains' weight; the column
    ratio subtracts p in the lowest air cell above, so a lithostatic layer still reads 1."""
    case, C = _case(tmp_path)
    alpha, p = _layer(C, 4)
    ambient = 7.0 * np.round(C[:, 0] / DX - 0.5)
    _time(case, "1", alpha, np.zeros((NX * NY, 3)), p + ambient, np.full(NX * NY, 10.0))
    s = rest.rest_state(case, "1")
    np.testing.assert_allclose(s.column_p_ratio, 1.0, rtol=1e-12)
    np.testing.assert_allclose(s.column_s_ratio, 1.0, rtol=1e-12)
    assert s.deep_nonpositive == 0


def test_viscous_normal_stress_enters_the_vertical_stress(tmp_path):
    # v = -k y inside the grains: dv/dy = -k, tau_yy = -2 rho nu k, sigma_yy = p + 2 rho nu k
    case, C = _case(tmp_path)
    alpha, p = _layer(C, 4)
    k, nu = 1e-3, 10.0
    U = np.zeros((NX * NY, 3))
    U[:, 1] = -k * C[:, 1]
    _time(case, "1", alpha, U, p, np.full(NX * NY, nu))
    s = rest.rest_state(case, "1")
    extra = 2 * RHO * nu * k / (0.5 * RHO * G * 4 * DX)
    # central differences are exact for a linear v in the interior rows; np.gradient's one-sided
    # differences at the lowest and highest row are exact too
    np.testing.assert_allclose(s.column_s_ratio, 1.0 + extra, rtol=1e-9)
    np.testing.assert_allclose(s.column_p_ratio, 1.0, rtol=1e-12)
    # kinetic energy by hand: sum over the 16 grain cells of 1/2 rho (k y)^2 dx dy
    y = C[:, 1][alpha > 0]
    assert s.kinetic_energy == pytest.approx(np.sum(0.5 * RHO * (k * y) ** 2 * DX * DX), rel=1e-12)


def test_checks_pass_at_rest_and_fail_on_motion_and_negative_pressure(tmp_path):
    case, C = _case(tmp_path)
    alpha, p = _layer(C, 4)
    n = NX * NY
    U_fast = np.zeros((n, 3))
    U_fast[:, 0] = 0.5
    _time(case, "0.1", alpha, U_fast, p, np.full(n, 10.0))  # the peak: flowing
    _time(case, "0.2", alpha, np.zeros((n, 3)), p, np.full(n, 10.0))
    _time(case, "0.3", alpha, np.zeros((n, 3)), p, np.full(n, 10.0))
    col = rest.RestHistory(case, [rest.rest_state(case, t) for t in ("0.1", "0.2", "0.3")], 0.2, 0.05)
    checks = {c.quantity: c for c in rest.rest_checks(col, window=0.5, mu_s=0.38)}
    assert all(c.passed for c in checks.values()), checks
    # a lithostatic column sits inside Rankine's band: 1/(1 + 0.38) = 0.725 .. 1/(1 - 0.38) = 1.613
    pressure = checks["column pressure / (rho g h/2)"]
    assert "admissible band [0.725, 1.61]" in pressure.note
    assert pressure.reference == pytest.approx(0.5 * (1 / 1.38 + 1 / 0.62))
    assert pressure.error == pytest.approx(abs(1 - pressure.reference) / (0.5 * (1 / 0.62 - 1 / 1.38)), rel=1e-9)

    # the same history with the last time still moving slowly and a negative deep pressure
    U_slow = np.zeros((n, 3))
    U_slow[:, 0] = 1e-3
    p_bad = p.copy()
    p_bad[0] = -50.0  # the lowest cell of the first column
    _time(case, "0.4", alpha, U_slow, p_bad, np.full(n, 10.0))
    hist = rest.RestHistory(case, [rest.rest_state(case, t) for t in ("0.1", "0.2", "0.3", "0.4")], 0.2, 0.05)
    bad = {c.quantity: c for c in rest.rest_checks(hist, window=0.5)}
    # kinetic energy ratio (1e-3 / 0.5)^2 = 4e-6 > 1e-6; median speed 1e-3 / 0.2 = 5e-3 > 1e-5
    assert bad["deposit kinetic energy / peak"].error == pytest.approx(4e-6, rel=1e-9)
    assert not bad["deposit kinetic energy / peak"].passed
    assert bad["deposit interior median speed"].error == pytest.approx(5e-3, rel=1e-9)
    assert not bad["deep deposit cells with p <= 0"].passed
    # column 0 lost (3.5 rho g dx + 50) dx of its depth sum, of rho g (4 dx)^2 / 2; without mu_s
    # the band is 1 -/+ 0.15, so the error is that loss in units of 0.15
    expect = (RHO * G * 3.5 * DX + 50.0) * DX / (0.5 * RHO * G * (4 * DX) ** 2)
    pressure = bad["column pressure / (rho g h/2)"]
    assert pressure.error == pytest.approx(expect / 0.15, rel=1e-9)
    assert pressure.simulated == pytest.approx(1 - expect, rel=1e-9)
    assert pressure.passed == (expect <= 0.15)


def test_pressure_band_by_hand():
    # plane strain: 1/(1 + mu), 1/(1 - mu); on an axis of revolution c = 2/sqrt(3)
    assert rest.pressure_band(0.5) == pytest.approx((2 / 3, 2.0))
    c = 2 / math.sqrt(3)
    assert rest.pressure_band(0.3, axisymmetric=True) == pytest.approx((1 / (1 + 0.3 * c), 1 / (1 - 0.3 * c)))
    # no yield, or one the passive state cannot hold (c mu_s >= 1): 1 -/+ weight
    assert rest.pressure_band(None, weight=0.2) == pytest.approx((0.8, 1.2))
    assert rest.pressure_band(0.9, axisymmetric=True) == pytest.approx((0.85, 1.15))


def test_rankine_active_ratio_by_hand():
    # plane strain at yield, principal axes along x and y: K = (1 - mu)/(1 + mu),
    # p / sigma_yy = (1 + K)/2 = 1/(1 + mu)
    mu = 0.3882
    K = (1 - mu) / (1 + mu)
    assert (1 + K) / 2 == pytest.approx(1 / (1 + mu))
    # on the axis of revolution (sigma_rr = sigma_tt = K sigma_yy): |tau| = (1 - K) sigma_yy / sqrt(3),
    # p = (1 + 2K) sigma_yy / 3, so mu = sqrt(3)(1 - K)/(1 + 2K) and p/sigma_yy = 1/(1 + 2 mu/sqrt(3))
    K3 = (math.sqrt(3) - mu) / (math.sqrt(3) + 2 * mu)
    assert math.sqrt(3) * (1 - K3) / (1 + 2 * K3) == pytest.approx(mu)
    assert (1 + 2 * K3) / 3 == pytest.approx(1 / (1 + 2 * mu / math.sqrt(3)))


def test_viscosity_field_name_follows_the_phase_order(tmp_path):
    case, _ = _case(tmp_path)
    assert rest.granular_viscosity_field(case) == "nu1"
    assert rest.static_friction(case) == pytest.approx(0.38)
    with pytest.raises(ValueError, match="no 'grains'"):
        rest.granular_viscosity_field(case, "grains")
