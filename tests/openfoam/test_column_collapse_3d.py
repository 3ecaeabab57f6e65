"""The columnCollapse3D tutorial (granularInterFoam on a wedge, EKT mu(I)) through its Allrun.

A copy of tutorials/columnCollapse3D at a = 1 and its 24 cells across the column,
run to 24 sqrt(H0/g), serial and on 2 processes: the deposit within the experiments and at rest
(issue 22: kinetic energy, interior speed, deep pressure, the columns' pressure against the
weight of the grains above, steady over the last half; ektfoam.validation.deposit_rest). The experimental numbers are the published fits worked out by
hand (Lube et al. 2004: 1.24 a, 0.88 a^(1/6); Lajeunesse et al. 2004 as quoted by Staron &
Hinch 2005: 2.0 a^(1/2), plateau 0.74); the volumes are those of the cylinder
(pi R0^2 H0) and of its wedge (tan(2.5 deg) R0^2 H0). The front is where the thickness
first falls below one grain diameter (frontGrains 1, d = 1 mm = 0.48 cell here).

Serial = parallel: the decomposed run (method simple, 2 x 1 x 1, split along r) gives the
serial deposit within TOL_PARALLEL. The two runs' linear solves differ in round-off (NOTES.md:
1e-5 relative in a short transient); over the ~2300 steps of the collapse at 10 cells (before
issue 22) this was measured at 1.1e-5 R0 on the runout, 2.4e-5 R0 on the height and 7e-7 on the
volume. The tolerances: 1e-3 R0 on the front and the height (0.024 cell at 24 cells) and 1e-5 on
the volume (the solver's own conservation error, 9e-6 at 16 cells).
"""
from __future__ import annotations

import json
import math
import re
import shutil
import subprocess
from pathlib import Path

import pytest

from ektfoam.cases.clone import clone_case
from ektfoam.validation import column_collapse as cc
from ektfoam.validation.command import validate_case
from ektfoam.validation.report import all_passed

TUTORIAL = Path(__file__).resolve().parents[2] / "tutorials" / "columnCollapse3D"
CELLS = 24
R0 = H0 = 0.05
TOL_PARALLEL = 1e-3   # on (L - R0)/R0 and H/R0 (fractions of R0): 0.024 cell at 24 cells
TOL_PARALLEL_VOLUME = 1e-5


def _allrun(case: Path, *options: str) -> subprocess.CompletedProcess:
    proc = subprocess.run(["./Allrun", "-cells", str(CELLS), *options], cwd=case, capture_output=True, text=True,
                          timeout=1200)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-2000:]
    return proc


@pytest.fixture(scope="module")
def serial(openfoam, tmp_path_factory) -> Path:
    case = clone_case(TUTORIAL, tmp_path_factory.mktemp("collapse3d") / "serial")
    _allrun(case)
    return case


@pytest.fixture(scope="module")
def parallel(serial, tmp_path_factory) -> Path:   # after the serial run: one solver at a time
    case = clone_case(TUTORIAL, tmp_path_factory.mktemp("collapse3d") / "parallel")
    _allrun(case, "-parallel")
    return case


def _rows(case: Path) -> dict[str, dict]:
    return {r["quantity"]: r for r in json.loads((case / "validation" / "results.json").read_text())}


def test_mesh_is_a_wedge(serial):
    log = (serial / "log.checkMesh").read_text()
    assert "Mesh OK." in log
    assert "Wedge front with angle 2.5 degrees" in log and "Wedge back with angle 2.5 degrees" in log
    # the block's edge on the axis is collapsed: one prism per cell row, no face on "axis"
    ny = math.ceil(1.25 * CELLS)
    assert re.search(rf"prisms:\s+{ny}\b", log)
    assert re.search(r"axis\s+0\s+0\s+ok \(empty\)", log)


def test_deposit_within_experiments(serial):
    rows = _rows(serial)
    assert all(r["passed"] for r in rows.values()), rows
    runout = rows["runout (L - R0)/R0"]["simulated"]
    assert 0.75 * 1.24 <= runout <= 1.25 * 2.0                      # a = 1: Lube 1.24, Lajeunesse 2.0
    height = rows["deposit height H/R0"]["simulated"]
    assert 0.6 * 0.74 <= height <= 1.4 * 0.88
    assert rows["granular volume (solver)"]["reference"] == pytest.approx(
        math.tan(math.radians(2.5)) * R0**2 * H0, rel=1e-9)
    assert rows["deposit volume 2 pi r dr"]["reference"] == pytest.approx(math.pi * R0**2 * H0, rel=1e-9)
    dep = cc.analyse(serial)
    # the column left its radius and its top came down; before the release h(r) is the cylinder
    assert dep.front[-1] > 1.5 * R0 and dep.height[-1] < 0.9 * H0
    assert dep.volume(0) == pytest.approx(math.pi * R0**2 * H0, rel=1e-9)
    assert (serial / "validation" / "columnCollapse3D_deposit.png").stat().st_size > 10_000


def test_deposit_at_rest(serial):
    """Issue 22: the deposit is at rest over the last half and carries the weight of its grains."""
    rows = _rows(serial)
    for q in ("deposit kinetic energy / peak", "deposit interior median speed", "deep deposit cells with p <= 0",
              "column pressure / (rho g h/2)", "runout and height change, last 50 %",
              "deposit change, last 50 %"):
        assert rows[q]["passed"], rows[q]
    assert rows["deposit kinetic energy / peak"]["tolerance"] == 1e-6
    assert rows["deposit interior median speed"]["tolerance"] == 1e-5
    # the pressure between Rankine's active and passive states on the axis, c = 2/sqrt(3):
    # 1/(1 + c mu_s) .. 1/(1 - c mu_s) at mu_s = 0.3882 is 0.690 .. 1.813, centre 1.251
    pressure = rows["column pressure / (rho g h/2)"]
    assert pressure["tolerance"] == 1.0
    assert pressure["reference"] == pytest.approx(0.5 * (1 / (1 + 0.3882 * 2 / 3**0.5) + 1 / (1 - 0.3882 * 2 / 3**0.5)),
                                                  rel=1e-3)
    assert (serial / "validation" / "rest.png").stat().st_size > 10_000


def test_planar_kind_refuses_the_wedge(serial, tmp_path):
    from ektfoam.validation import column_collapse

    with pytest.raises(ValueError, match="columnCollapseAxisymmetric"):
        column_collapse.validate(serial, {"kind": "columnCollapse"}, tmp_path)


def test_validation_fails_for_another_aspect_ratio(serial, tmp_path):
    # The a = 1 deposit validated as a = 4 must fail: there the runout band is
    # 0.75 x 1.6 x 2 = 2.4 .. 1.25 x 2.0 x 2 = 5.0.
    case = tmp_path / "case"
    shutil.copytree(serial, case)
    text = (case / "constant" / "column").read_text()
    (case / "constant" / "column").write_text(text.replace("aspectRatio 1;", "aspectRatio 4;"))
    _, checks = validate_case(case, tmp_path / "out")
    assert not {c.quantity: c for c in checks}["runout (L - R0)/R0"].passed
    assert not all_passed(checks)


def test_parallel_matches_serial(serial, parallel, record_property):
    assert (parallel / "processor1").is_dir()
    s, p = _rows(serial), _rows(parallel)
    assert all(r["passed"] for r in p.values()), p
    diff = {q: abs(p[q]["simulated"] - s[q]["simulated"]) for q in ("runout (L - R0)/R0", "deposit height H/R0")}
    dvol = abs(p["deposit volume 2 pi r dr"]["simulated"] / s["deposit volume 2 pi r dr"]["simulated"] - 1)
    record_property("serial_parallel", {**diff, "volume": dvol})
    print("serial - parallel:", diff, "volume", dvol)
    assert all(d <= TOL_PARALLEL for d in diff.values()), diff
    assert dvol <= TOL_PARALLEL_VOLUME


def test_bad_wedge_angle_stops_allrun(openfoam, tmp_path):
    from ektfoam.cases.clone import set_entries

    case = clone_case(TUTORIAL, tmp_path / "bad")
    set_entries(case / "constant" / "columnParameters", {"wedgeAngle": 30})
    proc = subprocess.run(["./Allrun"], cwd=case, capture_output=True, text=True, timeout=60)
    assert proc.returncode != 0
    assert "0 < wedgeAngle <= 10" in proc.stderr
    assert not (case / "log.granularInterFoam").exists()
