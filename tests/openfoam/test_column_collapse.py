"""The columnCollapse tutorial (interFoam, EKT mu(I)) through its Allrun, and its analysis.

A copy of tutorials/columnCollapse at a = 1 and its 24 cells across the column, run to the
tutorial's 24 sqrt(H0/g) with granularInterFoam's projection: the deposit within the experiments
and at rest (issue 22), and the same case with interFoam's own pressure correction and the
settings it shipped with before issue 22 (momentumPredictor yes, nuMax 10), which the rest
checks must fail. The
experimental numbers are the published fits worked out by hand here
(Lube et al. 2005: 1.2 a; Lajeunesse et al. 2005 as quoted by Lagree et al. 2011: 1.8 a).
The pure-analysis tests at the end need no OpenFOAM.
"""
from __future__ import annotations

import json
import math
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from ektfoam.cases.clone import clone_case, set_entries
from ektfoam.validation import column_collapse as cc
from ektfoam.validation.command import validate_case
from ektfoam.validation.report import all_passed

TUTORIAL = Path(__file__).resolve().parents[2] / "tutorials" / "columnCollapse"
CELLS = 24


@pytest.fixture(scope="module")
def collapsed(openfoam, tmp_path_factory) -> Path:
    case = clone_case(TUTORIAL, tmp_path_factory.mktemp("collapse") / "a1")
    proc = subprocess.run(["./Allrun", "-cells", str(CELLS)], cwd=case, capture_output=True, text=True,
                          timeout=900)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-2000:]
    return case


def test_tutorial_deposit_within_experiments(collapsed):
    rows = {r["quantity"]: r for r in json.loads((collapsed / "validation" / "results.json").read_text())}
    assert all(r["passed"] for r in rows.values()), rows
    runout = rows["runout (L - L0)/L0"]["simulated"]
    assert 0.75 * 1.2 <= runout <= 1.25 * 1.8
    # volume: L0 H0 dz = 0.05 x 0.05 x (0.05/24)
    assert rows["granular volume"]["reference"] == pytest.approx(0.05 * 0.05 * 0.05 / CELLS, rel=1e-9)
    dep = cc.analyse(collapsed)
    # the grains left the column and stopped: front beyond L0, the column lower than H0
    assert dep.front[-1] > 1.5 * dep.column.L0
    assert dep.height[-1] < dep.column.H0
    assert dep.height[0] == pytest.approx(dep.column.H0, rel=1e-6)
    assert (collapsed / "validation" / "columnCollapse_deposit.png").stat().st_size > 10_000


REST = ("deposit kinetic energy / peak", "deposit interior median speed", "deep deposit cells with p <= 0",
        "column pressure / (rho g h/2)")


def test_deposit_at_rest(collapsed):
    """Issue 22: over the last half the deposit is at rest (kinetic energy <= 1e-6 of its peak,
    interior median <= 1e-5 sqrt(g H0)), its deep pressure positive, its columns' pressure
    between Rankine's active and passive states of their weight, runout and height steady to
    1 %, at most 0.2 % of the volume displaced."""
    rows = {r["quantity"]: r for r in json.loads((collapsed / "validation" / "results.json").read_text())}
    for q in (*REST, "runout and height change, last 50 %", "deposit change, last 50 %"):
        assert rows[q]["passed"], rows[q]
    assert rows["deposit change, last 50 %"]["tolerance"] == 0.002
    assert rows["runout and height change, last 50 %"]["tolerance"] == 0.01
    # the front at one grain diameter (frontGrains 1): d = 1 mm
    assert cc.analyse(collapsed).h_front == pytest.approx(1e-3)
    assert (collapsed / "validation" / "rest.png").stat().st_size > 10_000


def test_rest_checks_fail_with_the_momentum_predictor(openfoam, tmp_path):
    """The collapse as shipped before issue 22 (interFoam's pressure correction with
    momentumPredictor yes, nuMax 10, p_rgh solved to 1e-7, maxCo 0.5) does not come to rest: its
    pressure oscillates and goes negative in the deposit. The checks must say so."""
    case = clone_case(TUTORIAL, tmp_path / "predictor")
    set_entries(case / "system" / "fvSolution", {"PIMPLE/momentumPredictor": True,
                                                  "PIMPLE/pressureCorrection": "diagonal",
                                                  "PIMPLE/nCorrectors": 3, "solvers/p_rgh/tolerance": 1e-7,
                                                  'solvers/"pcorr.*"/tolerance': 1e-5})
    set_entries(case / "system" / "controlDict", {"maxCo": 0.5, "maxAlphaCo": 0.5})
    set_entries(case / "constant" / "transportProperties", {"granular/granularMuICoeffs/nuMax": 10})
    proc = subprocess.run(["./Allrun", "-cells", str(CELLS)], cwd=case, capture_output=True, text=True,
                          timeout=900)
    assert proc.returncode != 0, "the validation passed a deposit that does not rest"
    rows = {r["quantity"]: r for r in json.loads((case / "validation" / "results.json").read_text())}
    failed = {q for q in REST if not rows[q]["passed"]}
    assert failed == set(REST), rows
    # the model said why, once
    log = (case / "log.granularInterFoam").read_text()
    assert log.count("has momentumPredictor on while the viscous Courant number") == 1


def test_validation_fails_for_another_aspect_ratio(collapsed, tmp_path):
    # The a = 1 deposit, validated as if the column had been a = 2.5, must fail: the
    # experimental runout there is 1.9 x 2.5^(2/3) = 3.5 .. 1.8 x 2.5 = 4.5.
    case = tmp_path / "case"
    shutil.copytree(collapsed, case)
    text = (case / "constant" / "column").read_text()
    (case / "constant" / "column").write_text(text.replace("aspectRatio 1;", "aspectRatio 2.5;"))
    _, checks = validate_case(case, tmp_path / "out")
    rows = {c.quantity: c for c in checks}
    assert not rows["runout (L - L0)/L0"].passed
    assert not all_passed(checks)


def test_bad_aspect_ratio_stops_allrun(openfoam, tmp_path):
    case = clone_case(TUTORIAL, tmp_path / "bad")
    proc = subprocess.run(["./Allrun", "-aspect", "-1"], cwd=case, capture_output=True, text=True, timeout=60)
    assert proc.returncode == 1
    assert "aspectRatio = -1 (-aspect): must be > 0" in proc.stderr
    assert not any(case.glob("log.*"))  # refused before Allclean, blockMesh or the solver


# --- analysis without OpenFOAM ------------------------------------------------------------

def test_experimental_fits_by_hand():
    assert cc.runout_lube(0.5) == pytest.approx(0.6)
    assert cc.runout_lube(2.0) == pytest.approx(2.4)
    assert cc.runout_lube(3.375) == pytest.approx(1.9 * 2.25)       # 3.375^(2/3) = 2.25
    assert cc.runout_lajeunesse(2.0) == pytest.approx(3.6)
    assert cc.runout_lajeunesse(8.0) == pytest.approx(2.3 * 4.0)
    assert cc.height_lube(0.7) == pytest.approx(0.7)
    assert cc.height_lube(2.0 ** 2.5) == pytest.approx(2.0)          # (2^2.5)^0.4 = 2
    with pytest.raises(ValueError, match="aspect ratio"):
        cc.runout_lube(0.0)


def test_runout_check_band():
    # accepted 0.75 x 1.2 = 0.9 .. 1.25 x 1.8 = 2.25: centre 1.575, half-width 0.675
    inside = cc.runout_check(1.0, 1.5, 0.25)
    assert inside.passed and inside.error == pytest.approx(0.075 / 0.675)
    assert inside.reference == pytest.approx(1.575) and inside.tolerance == 1.0
    assert "sits at 44 % of the band" in inside.note
    edge = cc.runout_check(1.0, 2.25, 0.25)
    assert edge.passed and edge.error == pytest.approx(1.0)
    low = cc.runout_check(1.0, 0.8, 0.25)
    assert not low.passed and low.error == pytest.approx(0.775 / 0.675)
    high = cc.runout_check(1.0, 2.5, 0.25)
    assert not high.passed and high.error == pytest.approx(0.925 / 0.675)


def test_front_position_walks_out_from_the_column():
    x = np.arange(10) + 0.5
    h = np.array([2.0, 2.0, 1.5, 1.0, 0.5, 0.1, 0.0, 0.6, 0.6, 0.0])   # detached heap at 7-8
    # h crosses 0.3 between x = 4.5 (0.5) and 5.5 (0.1): 4.5 + 0.2/0.4 = 5.0
    assert cc.front_position(x, h, 0.3) == pytest.approx(5.0)
    assert cc.front_position(x, np.zeros(10), 0.3) == 0.0
    assert cc.front_position(x, np.ones(10), 0.3) == x[-1]


def test_deposit_thickness_of_a_synthetic_field(tmp_path):
    # A 4 x 3 grid of unit cells with alpha = 1 in the bottom row and 0.5 above it in the
    # first column: h = (1.5, 1, 1, 1).
    from foamlib import FoamFieldFile

    case = tmp_path / "c"
    (case / "0").mkdir(parents=True)
    (case / "1").mkdir()
    xs, ys = np.meshgrid(np.arange(4) + 0.5, np.arange(3) + 0.5)
    C = np.c_[xs.ravel(), ys.ravel(), np.full(12, 0.5)]
    alpha = np.zeros(12)
    alpha[:4] = 1.0
    alpha[4] = 0.5
    for time, name, cls, value in (("0", "C", "volVectorField", C), ("1", cc.PHASE, "volScalarField", alpha)):
        path = case / time / name
        path.write_text("")
        f = FoamFieldFile(path)
        f.header = {"version": 2.0, "format": "ascii", "class": cls, "object": name}
        f.dimensions = [0, 1, 0, 0, 0, 0, 0] if name == "C" else [0, 0, 0, 0, 0, 0, 0]
        f.internal_field = value
        f.boundary_field = {}
    x, h = cc.deposit_profile(case, "1")
    np.testing.assert_allclose(x, [0.5, 1.5, 2.5, 3.5])
    np.testing.assert_allclose(h, [1.5, 1.0, 1.0, 1.0])
