"""The sidewallChute tutorial through its Allrun, small: 16 x 16 cells (the tutorial has 32 x 32).

What is recomputed here by hand, not read from the validation code: the weight along the slope
of the slice, g sin(theta) W H L; the hydrostatic pressure g cos(theta) (H - z); the 2D Bagnold
surface velocity of the Jop-Forterre-Pouliquen law, whose I_theta inverts in closed form,
I_theta = I_0 (tan theta - mu_s)/(mu_2 - tan theta). The coarse mesh carries a large
discretisation error against the cross-section reference (measured: docs/sidewallChute.md),
so the comparisons with the reference get the coarse-mesh tolerances set below, the exact ones
(balance, symmetry, pressure) keep the tutorial's.

mpirun -np 2 (the gap split in two, method simple) against serial: the same converged steady
state, U within 1e-8 of its maximum (measured 5.7e-11 on 16 x 16: docs/sidewallChute.md).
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
from ektfoam.cases.read import cell_centres, scalar_field, vector_field
from ektfoam.validation.command import validate_case
from ektfoam.validation.report import all_passed

TUTORIAL = Path(__file__).resolve().parents[2] / "tutorials" / "sidewallChute"
NY = 16
W, H, THETA, G = 0.02, 0.02, 25.0, 9.81
MU_S, MU_2, I_0, D, PHI = math.tan(math.radians(20.9)), math.tan(math.radians(32.76)), 0.279, 5.3e-4, 0.6
#: against the cross-section reference on 16 x 16 cells (measured errors, docs/sidewallChute.md)
COARSE = {  # measured on 16 x 16: 0.284, 0.220, 0.087, 0.223, 0.021 (x 1.25, rounded up)
    "surfaceVelocity": 0.36,
    "surfaceProfileRms": 0.28,
    "centreProfileRms": 0.11,
    "flowingDepth": 0.28,
    "sidewallShare": 0.03,
}
PAR_TOL = 1e-8  # measured 5.7e-11 on 16 x 16 (both runs converged to the Ux initial residual 1e-12)


def _allrun(case: Path, *args: str, timeout: float = 900) -> subprocess.CompletedProcess[str]:
    return subprocess.run(["./Allrun", *args], cwd=case, capture_output=True, text=True, timeout=timeout)


def _small(dst: Path) -> Path:
    case = clone_case(TUTORIAL, dst)
    set_entries(case / "constant" / "chute", {"ny": NY})
    set_entries(case / "system" / "ektValidation", {"referenceCells": 64, **COARSE})
    return case


def _results(case: Path) -> dict[str, dict]:
    return {r["quantity"]: r for r in json.loads((case / "validation" / "results.json").read_text())}


def _latest(case: Path) -> str:
    return max((p.name for p in case.iterdir() if p.is_dir() and p.name.replace(".", "").isdigit()), key=float)


@pytest.fixture(scope="module")
def serial(openfoam, tmp_path_factory) -> Path:
    case = _small(tmp_path_factory.mktemp("chute") / "serial")
    proc = _allrun(case)
    assert proc.returncode == 0, proc.stdout[-4000:] + proc.stderr[-2000:]
    return case


def test_small_case_validates(serial):
    res = _results(serial)
    assert all(r["passed"] for r in res.values()), {k: v for k, v in res.items() if not v["passed"]}
    # the weight along the slope of the slice, by hand (L = one cell: W / NY)
    weight = G * math.sin(math.radians(THETA)) * W * H * (W / NY)
    assert res["momentum balance"]["reference"] == pytest.approx(weight, rel=1e-9)
    assert res["momentum balance"]["error"] < 1e-6
    assert (serial / "validation" / "sidewallChute_profiles.png").stat().st_size > 20_000


def test_fields_against_hand_values(serial):
    t = _latest(serial)
    C = cell_centres(serial, "0")
    U = vector_field(serial, t, "U")
    p = scalar_field(serial, t, "p")
    # hydrostatic pressure: gravity normal to the base is in p_rgh, exactly
    gc = G * math.cos(math.radians(THETA))
    assert np.max(np.abs(p - gc * (H - C[2]))) < 1e-9 * gc * H
    # the surface row is symmetric, maximal at mid-gap and falls monotonically to both walls
    top = np.abs(C[2] - C[2].max()) < 1e-9
    order = np.argsort(C[1][top])
    u_top = U[0][top][order]
    np.testing.assert_allclose(u_top, u_top[::-1], rtol=0, atol=1e-9 * u_top.max())
    assert np.all(np.diff(u_top[: NY // 2]) > 0)
    # much slower than the 2D Bagnold flow of the same bed at the same angle
    tan = math.tan(math.radians(THETA))
    I_theta = I_0 * (tan - MU_S) / (MU_2 - tan)
    z_top = C[2].max()
    u_bagnold = 2 / 3 * I_theta * math.sqrt(PHI * G * math.cos(math.radians(THETA))) / D * (H**1.5 - (H - z_top) ** 1.5)
    assert u_bagnold == pytest.approx(1.0868, rel=2e-3)  # I_theta = 0.1329, top cell centre H/32 below the surface
    assert u_top.max() < 0.5 * u_bagnold
    row = _results(serial)["centre surface velocity / 2D Bagnold"]
    assert row["simulated"] == pytest.approx(u_top.max() / u_bagnold, rel=1e-6)


def test_validation_fails_for_another_material(serial, tmp_path):
    # the same fields judged as the EKT material's: its reference flows about twice as fast
    case = tmp_path / "case"
    shutil.copytree(serial, case)
    text = (TUTORIAL / "constant" / "materials" / "EKT").read_text()
    (case / "constant" / "transportProperties").write_text(text)
    _, checks = validate_case(case, tmp_path / "out")
    rows = {c.quantity: c for c in checks}
    assert not rows["centre surface velocity"].passed
    assert rows["momentum balance"].passed
    assert not all_passed(checks)


def test_parallel_equals_serial(serial, tmp_path):
    case = _small(tmp_path / "parallel")
    proc = _allrun(case, "-parallel")
    assert proc.returncode == 0, proc.stdout[-4000:] + proc.stderr[-2000:]
    assert (case / "processor1").is_dir()
    a = vector_field(serial, _latest(serial), "U")
    b = vector_field(case, _latest(case), "U")
    err = float(np.max(np.abs(a - b)) / np.max(np.abs(a)))
    print(f"parallel vs serial: max |dU| / max |U| = {err:.2e}")
    assert err <= PAR_TOL


def test_bad_options_stop_allrun(openfoam, tmp_path):
    case = clone_case(TUTORIAL, tmp_path / "bad")
    proc = _allrun(case, "-material", "sand")
    assert proc.returncode != 0
    assert "no constant/materials/sand" in proc.stderr
    proc = _allrun(case, "-mesh", "3")
    assert proc.returncode != 0 and "must be an integer >= 4" in proc.stderr
    assert not (case / "log.buoyantBoussinesqSimpleFoam").exists()
