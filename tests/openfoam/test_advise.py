"""``ektfoam advise`` on a tutorial result: the visited range and the recommendation are checked
against independent evaluations (the nominal I of the case; the recommended law re-evaluated)."""
from __future__ import annotations

import math
import re
import shutil
import subprocess
import sys

import numpy as np
import pytest

from ektfoam.advise import advise
from ektfoam.model import EKT
from ektfoam.tables import build_ekt_table


@pytest.fixture(scope="module")
def plane_shear_result(openfoam, repo_root, tmp_path_factory):
    case = tmp_path_factory.mktemp("advise") / "planeShear"
    shutil.copytree(repo_root / "tutorials" / "planeShear", case)
    proc = subprocess.run(["./Allrun"], cwd=case, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    return case


def _nominal_I(case):
    """I of the imposed shear, written out here: (U_w/H) d / sqrt(rho p_k / rho_p)."""
    from ektfoam.validation.plane_shear import read_setup

    st = read_setup(case)
    return st.U_w / st.H * st.d / math.sqrt(st.rho * st.p_kinematic / st.rho_p)


@pytest.mark.parametrize("accuracy", [1e-2, 1e-3, 1e-6])
def test_advise_plane_shear(plane_shear_result, accuracy):
    a = advise(plane_shear_result, accuracy=accuracy)
    I0 = _nominal_I(plane_shear_result)
    assert a.I_range[0] == pytest.approx(I0, rel=1e-6)
    assert a.I_range[1] == pytest.approx(I0, rel=1e-6)
    assert a.cells_I_zero == 0 and a.cells_p_floored == 0
    assert a.regularisation["kind"] == "cap" and a.regularisation["cells_at_cap"] == 0
    # the recommendation really meets the accuracy over the visited range
    m = EKT(0.7, 0.5)
    I = np.geomspace(a.I_range[0], a.I_range[1], 50) if a.I_range[1] > a.I_range[0] else np.array([I0])
    ref = m.mu(I)
    if a.jop_adequate:
        assert a.recommendation.startswith("law JopForterrePouliquen")
        ms, m2, i0 = (float(x) for x in re.findall(r"(?:mu_s|mu_2|I_0) ([0-9.eE+-]+);", a.recommendation))
        err = np.max(np.abs((ms + (m2 - ms) / (1 + i0 / I)) / ref - 1))
    else:
        assert a.recommendation.startswith("law EKTtable")
        t = build_ekt_table(m, a.table["tolerance"], a.table["I_min"], a.table["I_max"])
        err = np.max(np.abs(t.mu(I) / ref - 1))
    assert err <= accuracy
    # a closed form cannot reach 1e-6 on a curve that is not of its form
    if accuracy == 1e-6:
        assert not a.jop_adequate


def test_advise_counts_cap_cells(plane_shear_result, tmp_path):
    """Lower nuMax below the steady viscosity: every cell must then count as capped."""
    case = tmp_path / "capped"
    shutil.copytree(plane_shear_result, case)
    tp = case / "constant" / "transportProperties"
    tp.write_text(re.sub(r"nuMax\s+[^;]+;", "nuMax 1e-5;", tp.read_text()))
    a = advise(case, accuracy=1e-3)
    assert a.regularisation["cells_at_cap"] == a.granular_cells > 0


def test_advise_cli_bad_input(plane_shear_result, tmp_path):
    r = subprocess.run([sys.executable, "-m", "ektfoam.cli", "advise", str(tmp_path / "nope")],
                       capture_output=True, text=True)
    assert r.returncode == 2 and "no such case" in r.stderr
    r = subprocess.run([sys.executable, "-m", "ektfoam.cli", "advise", str(plane_shear_result),
                        "--accuracy", "2"], capture_output=True, text=True)
    assert r.returncode == 2 and "--accuracy" in r.stderr


def _check_recommendation(a, m, visited_I):
    """The recommended law meets the accuracy at the I the scene visited (re-evaluated here)."""
    I = visited_I[(visited_I > 0)]
    ref = m.mu(I)
    if a.jop_adequate:
        ms, m2, i0 = (float(x) for x in re.findall(r"(?:mu_s|mu_2|I_0) ([0-9.eE+-]+);", a.recommendation))
        err = np.max(np.abs((ms + (m2 - ms) * I / (i0 + I)) / ref - 1))
    else:
        t = build_ekt_table(m, a.table["tolerance"], a.table["I_min"], a.table["I_max"])
        err = np.max(np.abs(t.mu(I) / ref - 1))
    assert err <= a.accuracy, (a.recommendation, err)


def _visited_I(case, time, phase=None):
    """I per granular cell from the model's own written field I (writeFields (I ...))."""
    from ektfoam.cases.read import scalar_field

    I = scalar_field(case, time, "I")
    if phase:
        I = I[scalar_field(case, time, f"alpha.{phase}", I.size) > 0.5]
    return I


@pytest.fixture(scope="module")
def inclined_result(openfoam, repo_root, tmp_path_factory):
    from ektfoam.cases.clone import set_entries

    case = tmp_path_factory.mktemp("advise") / "inclinedPlane"
    shutil.copytree(repo_root / "tutorials" / "inclinedPlane" / "pimpleFoam", case)
    # the coarse settings of test_inclined_plane.py (32 cells: pressure RMS 2.6e-3, larger step)
    set_entries(case / "system" / "blockMeshDict", {"ny": 32})
    set_entries(case / "system" / "ektValidation", {"pressureRms": 5e-3})
    set_entries(case / "system" / "controlDict", {"maxDeltaT": 2e-3})
    proc = subprocess.run(["./Allrun"], cwd=case, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    return case


@pytest.fixture(scope="module")
def collapse_result(openfoam, repo_root, tmp_path_factory):
    case = tmp_path_factory.mktemp("advise") / "columnCollapse"
    shutil.copytree(repo_root / "tutorials" / "columnCollapse", case)
    proc = subprocess.run(["./Allrun", "-cells", "12"], cwd=case, capture_output=True, text=True)  # as test_column_collapse.py
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    return case


@pytest.mark.parametrize("accuracy", [1e-2, 1e-4])
def test_advise_inclined_plane(inclined_result, accuracy):
    from ektfoam.cases.read import latest_time

    a = advise(inclined_result, accuracy=accuracy)
    t = latest_time(inclined_result)
    I = _visited_I(inclined_result, t)
    # advise recomputes I from U and p; the model wrote its own: they agree
    assert a.I_range[0] == pytest.approx(I.min(), rel=1e-6)
    assert a.I_range[1] == pytest.approx(I.max(), rel=1e-6)
    # Bagnold flow: the bulk I is I_theta (25 deg)
    from ektfoam.validation.bagnold import inertial_number

    I_theta = inertial_number(EKT(0.7, 0.5), 25.0)
    assert a.I_percentiles["p50"] == pytest.approx(I_theta, rel=0.02)
    _check_recommendation(a, EKT(0.7, 0.5), I)


@pytest.mark.parametrize("accuracy", [1e-2, 1e-3])
def test_advise_column_collapse_mid_flow(collapse_result, accuracy):
    """Mid-collapse (the front running): interFoam, p in Pa, granular cells only."""
    from foamlib import FoamCase

    times = [t.name for t in FoamCase(collapse_result)]
    mid = times[len(times) // 4]
    a = advise(collapse_result, accuracy=accuracy, time=mid)
    I = _visited_I(collapse_result, mid, phase="granular")
    assert a.granular_cells == I.size > 0
    pos = I[I > 0]
    # interFoam corrects the viscosity before the momentum solve: the written I lags the
    # written U and p (from which advise computes I) by one time step of a transient flow
    assert a.I_range[0] == pytest.approx(pos.min(), rel=0.05)
    # the largest I sits in a front cell (alpha ~ 0.5), where interface alphaWeighted (the
    # default since issue 17) changes the stress fastest from one step to the next: 5.5 % measured
    assert a.I_range[1] == pytest.approx(pos.max(), rel=0.08)
    assert a.I_percentiles["p50"] == pytest.approx(np.median(pos), rel=0.05)
    assert a.regularisation["kind"] == "cap"
    _check_recommendation(a, EKT(0.7, 0.5), I)
