"""granularInterFoam (src/solvers): interFoam with a projection pressure correction.

- ``pressureCorrection diagonal`` is interFoam itself: a few steps of the column collapse give
  the fields interFoam gives, to round-off;
- ``projection`` (the default) differs from it, and is refused without the momentum predictor
  (the viscous terms would never be solved) with an error that names the keywords;
- a misspelt ``pressureCorrection`` is refused with the legal names.

The deposit at rest and its mesh convergence under the projection are the collapse tutorials'
tests (test_column_collapse.py, test_column_collapse_3d.py) and docs/rest.md.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from ektfoam.cases.clone import clone_case, set_entries
from ektfoam.cases.read import scalar_field, vector_field
from ektfoam.cases.runner import run_application
from ektfoam.studies.extremes import prepare_with_allrun

TUTORIAL = Path(__file__).resolve().parents[2] / "tutorials" / "columnCollapse"
CELLS = 8
STEPS_END = 0.02  # [s]: about 60 steps of the collapse at 8 cells


def _prepared(tmp_path: Path, name: str, application: str, pimple: dict) -> Path:
    case = clone_case(TUTORIAL, tmp_path / name)
    set_entries(case / "constant" / "columnParameters", {"endTime": 0})
    prepare_with_allrun(case, ["-cells", str(CELLS)], "granularInterFoam")
    set_entries(case / "system" / "controlDict", {"application": application, "endTime": STEPS_END,
                                                   "writeInterval": STEPS_END})
    set_entries(case / "system" / "fvSolution", {f"PIMPLE/{k}": v for k, v in pimple.items()})
    return case


def _fields(case: Path) -> dict[str, np.ndarray]:
    t = f"{STEPS_END:g}"
    n = vector_field(case, t, "U").shape[1]
    return {"U": vector_field(case, t, "U", n), "p_rgh": scalar_field(case, t, "p_rgh", n),
            "alpha.granular": scalar_field(case, t, "alpha.granular", n)}


def test_diagonal_is_interfoam_and_projection_is_not(openfoam, tmp_path):
    diagonal = {"momentumPredictor": True, "pressureCorrection": "diagonal", "nCorrectors": 3}
    runs = {}
    for name, app, pimple in (("interFoam", "interFoam", diagonal),
                              ("diagonal", "granularInterFoam", diagonal),
                              ("projection", "granularInterFoam", {"momentumPredictor": True, "nCorrectors": 1})):
        case = _prepared(tmp_path, name, app, pimple)
        run_application(app, case, timeout=600)
        runs[name] = _fields(case)
    ref = runs["interFoam"]
    for f, v in runs["diagonal"].items():
        scale = max(float(np.abs(ref[f]).max()), 1e-30)
        assert float(np.abs(v - ref[f]).max()) <= 1e-9 * scale, f
    # the projection's flow is a different discretisation of the same collapse: close, not equal
    # (the grains' cells; the air's early transient differs more)
    grains = ref["alpha.granular"] > 0.5
    du = float(np.abs(runs["projection"]["U"] - ref["U"])[:, grains].max() / np.abs(ref["U"][:, grains]).max())
    assert 1e-6 < du < 0.25, du


def test_projection_without_the_predictor_is_refused(openfoam, tmp_path):
    case = _prepared(tmp_path, "nopredictor", "granularInterFoam", {"momentumPredictor": False})
    proc = run_application("granularInterFoam", case, check=False, timeout=120)
    log = (case / "log.granularInterFoam").read_text()
    assert proc.returncode != 0
    assert "pressureCorrection projection needs momentumPredictor yes" in log
    assert "fvSolution" in log and "pressureCorrection diagonal" in log
    assert "Starting time loop" not in log  # refused before the first step


def test_misspelt_correction_is_refused(openfoam, tmp_path):
    case = _prepared(tmp_path, "typo", "granularInterFoam", {"pressureCorrection": "projektion"})
    proc = run_application("granularInterFoam", case, check=False, timeout=120)
    log = (case / "log.granularInterFoam").read_text()
    assert proc.returncode != 0
    assert "projektion" in log and "projection" in log and "diagonal" in log
