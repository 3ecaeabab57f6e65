"""granularInterFoam (src/solvers): interFoam with a projection pressure correction.

- ``pressureCorrection diagonal`` is interFoam itself: a few steps of the column collapse give
  the fields interFoam gives, to round-off;
- ``projection`` (the default) differs from it, and is refused without the momentum predictor
  (the viscous terms would never be solved) with an error that names the keywords;
- a misspelt ``pressureCorrection``, ``faceCoupling`` or ``compressionVelocity`` is refused with
  the legal names, before the first step;
- ``faceCoupling viscous`` with ``compressionVelocity dense`` (docs/rest.md, "The fourth step")
  brings the 16-cell collapse to rest with at most a fifth of the shipped run's displacement.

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


@pytest.mark.parametrize("file, entry, value, legal", [
    ("fvSolution", "PIMPLE/faceCoupling", "viscus", ("inertial", "viscous")),
    ("fvSolution", 'solvers/"alpha.granular.*"/compressionVelocity', "heavy", ("mixture", "dense")),
], ids=["faceCoupling", "compressionVelocity"])
def test_misspelt_rest_option_is_refused(openfoam, tmp_path, file, entry, value, legal):
    case = _prepared(tmp_path, "typo", "granularInterFoam", {})
    set_entries(case / "system" / file, {entry: value})
    proc = run_application("granularInterFoam", case, check=False, timeout=120)
    log = (case / "log.granularInterFoam").read_text()
    assert proc.returncode != 0
    assert value in log and all(word in log for word in legal), log[-2000:]
    assert "Starting time loop" not in log  # refused before the first step


# --- the options for deposits at rest (docs/rest.md, "The face coupling") ------------------------

REST_CELLS = 16


def _collapse(tmp_path: Path, name: str, options: dict) -> dict:
    import json
    import subprocess

    case = clone_case(TUTORIAL, tmp_path / name)
    if options:
        set_entries(case / "system" / "fvSolution", options)
    proc = subprocess.run(["./Allrun", "-cells", str(REST_CELLS)], cwd=case, capture_output=True, text=True,
                          timeout=900)
    assert (case / "validation" / "results.json").exists(), proc.stdout[-3000:] + proc.stderr[-2000:]
    return {r["quantity"]: r for r in json.loads((case / "validation" / "results.json").read_text())}


def test_rest_options_stop_the_creep(openfoam, tmp_path):
    """The 16-cell collapse to 24 sqrt(H0/g): with faceCoupling viscous and compressionVelocity
    dense the deposit displaces at most 1/5 of what it does with the defaults over the last half
    (measured 2.0e-5 against 1.9e-3 of its volume), its interior is at rest to 1e-6 sqrt(g H0)
    (measured 5.6e-7 against 7.4e-6), and the deposit stays within the experiments."""
    shipped = _collapse(tmp_path, "shipped", {})
    rest = _collapse(tmp_path, "rest", {"PIMPLE/faceCoupling": "viscous",
                                        'solvers/"alpha.granular.*"/compressionVelocity': "dense"})
    change = "deposit change, last 50 %"
    assert rest[change]["simulated"] <= 0.2 * shipped[change]["simulated"], (rest[change], shipped[change])
    assert rest["deposit interior median speed"]["error"] <= 1e-6, rest["deposit interior median speed"]
    for q in ("deposit kinetic energy / peak", "deep deposit cells with p <= 0", "runout (L - L0)/L0",
              "deposit height H/L0", "runout and height change, last 50 %", "granular volume"):
        assert rest[q]["passed"], rest[q]
