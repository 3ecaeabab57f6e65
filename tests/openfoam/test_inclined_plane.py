"""The inclinedPlane/pimpleFoam tutorial through its Allrun, against analytic profiles.

Coarse copies of tutorials/inclinedPlane/pimpleFoam (32 cells across the layer instead of
64). The references are recomputed here from the case parameters, not read from the
validation's output:

- Newtonian film (nu = 8e-4 m2/s, h = 0.02 m, theta = 25 deg): Nusselt depth average
  g sin(theta) h^2 / (3 nu) = 9.81 x 0.4226183 x 4e-4 / 2.4e-3 = 0.6909808 m/s;
- granular layer (EKT e_n = 0.7, mu_p = 0.5, d = 1 mm, rho/rho_p = 1400/2500): Bagnold depth
  average 0.6 u(h) with I_theta from mu(I_theta) = tan(25 deg) solved by brentq here.
"""
from __future__ import annotations

import json
import math
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest
from scipy.optimize import brentq

from ektfoam.cases.clone import clone_case, set_entries
from ektfoam.validation import inclined_plane
from ektfoam.validation.command import validate_case
from ektfoam.validation.report import all_passed

TUTORIAL = Path(__file__).resolve().parents[2] / "tutorials" / "inclinedPlane" / "pimpleFoam"
NY = 32


def _allrun(case: Path, *args: str, timeout: float = 600) -> subprocess.CompletedProcess[str]:
    return subprocess.run(["./Allrun", *args], cwd=case, capture_output=True, text=True, timeout=timeout)


def _coarse(tmp: Path, name: str) -> Path:
    case = clone_case(TUTORIAL, tmp / name)
    set_entries(case / "system" / "blockMeshDict", {"ny": NY})
    # measured on this platform: the wall-cell pressure defect of the collocated scheme
    # scales about as dy^2 (RMS 8e-4 on 64 cells, 2.6e-3 on 32): tolerance for 32 cells
    set_entries(case / "system" / "ektValidation", {"pressureRms": 5e-3})
    # coarser cells tolerate a larger step (stable at 4e-3 on 32 cells; 1e-3 on 64)
    set_entries(case / "system" / "controlDict", {"maxDeltaT": 2e-3})
    return case


def _results(case: Path) -> dict[str, dict]:
    rows = json.loads((case / "validation" / "results.json").read_text())
    return {r["quantity"]: r for r in rows}


@pytest.fixture(scope="module")
def granular(openfoam, tmp_path_factory) -> Path:
    case = _coarse(tmp_path_factory.mktemp("inclined"), "granular")
    proc = _allrun(case)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-2000:]
    return case


def test_newtonian_film_matches_nusselt(openfoam, tmp_path):
    case = _coarse(tmp_path, "newtonian")
    set_entries(case / "constant" / "transportProperties", {"transportModel": "Newtonian"})
    proc = _allrun(case)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-2000:]
    res = _results(case)
    assert res["Nusselt profile RMS"]["error"] < 1e-3
    hand = 9.81 * math.sin(math.radians(25)) * 0.02 ** 2 / (3 * 8e-4)
    assert res["mean velocity"]["reference"] == pytest.approx(hand, rel=1e-6)
    assert res["mean velocity"]["simulated"] == pytest.approx(hand, rel=2e-3)
    # a 10 % different viscosity in the reference must be caught
    set_entries(case / "constant" / "transportProperties", {"nu": 8.8e-4})
    _, checks = validate_case(case, tmp_path / "perturbed")
    assert not all_passed(checks)


def test_granular_layer_matches_bagnold(granular):
    from ektfoam.model import EKT

    res = _results(granular)
    assert all(r["passed"] for r in res.values()), res
    m = EKT(0.7, 0.5)
    t = math.tan(math.radians(25))
    I_theta = math.exp(brentq(lambda s: float(m.mu(math.exp(s))) - t, math.log(1e-6), math.log(5.0), xtol=1e-14))
    u_mean = 0.6 * 2 / 3 * I_theta * math.sqrt(1400 / 2500 * 9.81 * math.cos(math.radians(25))) * 0.02 ** 1.5 / 1e-3
    assert res["mean velocity"]["reference"] == pytest.approx(u_mean, rel=1e-9)
    assert res["mean velocity"]["simulated"] == pytest.approx(u_mean, rel=0.01)
    assert res["Bagnold profile RMS"]["error"] < 0.01
    # the model's own stress ratio in the bulk is tan(theta): mu(I) and the momentum balance agree
    assert res["stress ratio mu in the bulk"]["simulated"] == pytest.approx(t, rel=1e-3)
    assert (granular / "validation" / "inclinedPlane_profile.png").stat().st_size > 10_000


def test_validation_fails_against_another_angle(granular, tmp_path):
    # The same result validated against the Bagnold profile of 26 deg must fail: I_theta
    # grows by about 30 % per degree here.
    case = tmp_path / "case"
    shutil.copytree(granular, case)
    r = math.radians(26.0)
    (case / "constant" / "slope").write_text(
        f"theta 26;\ng 9.81;\nSu ({9.81 * math.sin(r):.10g} {-9.81 * math.cos(r):.10g} 0);\n")
    _, checks = validate_case(case, tmp_path / "out")
    rows = {c.quantity: c for c in checks}
    assert not rows["Bagnold profile RMS"].passed
    assert not all_passed(checks)


def test_inconsistent_slope_file_is_refused(granular, tmp_path):
    case = tmp_path / "case"
    shutil.copytree(granular, case)
    (case / "constant" / "slope").write_text("theta 26;\ng 9.81;\nSu (4.14589 -8.89088 0);\n")
    with pytest.raises(ValueError, match="does not match theta"):
        inclined_plane.read_case(case)


def test_steady_state_time_definition():
    t = np.linspace(0, 10, 101)
    u = 1 - np.exp(-t)
    # |u - u_end| <= 1e-3 |u_end| first holds for good where exp(-t) - exp(-10) <= 1e-3 u_end
    expected = t[np.nonzero(np.abs(u - u[-1]) > 1e-3 * u[-1])[0][-1] + 1]
    assert inclined_plane.steady_state_time(t, u, 1e-3) == expected
    assert 6.8 < expected < 7.0


@pytest.mark.slow
def test_steep_angle_through_allrun_option(openfoam, tmp_path):
    case = _coarse(tmp_path, "steep")
    proc = _allrun(case, "-angle", "29")
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-2000:]
    assert "theta       29;" in (case / "constant" / "slope").read_text()
    assert _results(case)["Bagnold profile RMS"]["error"] < 0.01


def test_bad_angle_stops_allrun(openfoam, tmp_path):
    case = clone_case(TUTORIAL, tmp_path / "bad")
    proc = _allrun(case, "-angle", "95")
    assert proc.returncode != 0
    assert "theta = 95 (-angle): must satisfy 0 < theta < 90" in proc.stderr
    assert not (case / "log.pimpleFoam").exists()


INTERFOAM = TUTORIAL.parent / "interFoam"


@pytest.mark.slow
def test_interfoam_layer_under_air_matches_bagnold(openfoam, tmp_path):
    # 48 cells over 0.03 m: 32 in the layer
    case = clone_case(INTERFOAM, tmp_path / "interFoam")
    set_entries(case / "system" / "blockMeshDict", {"ny": 48})
    set_entries(case / "system" / "controlDict", {"maxDeltaT": 2e-3})
    proc = _allrun(case)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-2000:]
    res = _results(case)
    assert res["Bagnold profile RMS"]["error"] < 0.01
    assert res["layer depth sum(alpha dy)"]["simulated"] == pytest.approx(0.02, rel=1e-3)
    # interFoam's gravity is the normal component only; the along-slope part is the zone force
    g = np.asarray(inclined_plane.dictionary(case / "constant" / "g")["value"], float)
    np.testing.assert_allclose(g, [0, -9.81 * math.cos(math.radians(25)), 0], rtol=1e-9)
