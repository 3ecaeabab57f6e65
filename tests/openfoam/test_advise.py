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

from ektfoam.advise import advise, format_advice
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
    # 12 cells: coarser than the tutorial's validated 24 (at 12 its rest checks fail, the free
    # surface's one-cell layer creeps, docs/rest.md); advise needs the flow, not the checks
    proc = subprocess.run(["./Allrun", "-cells", "12"], cwd=case, capture_output=True, text=True)
    log = case / "log.granularInterFoam"
    assert log.is_file() and log.read_text().rstrip().endswith("End"), proc.stdout[-3000:] + proc.stderr[-3000:]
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

    from ektfoam.cases.read import dictionary

    # 2 sqrt(H0/g): the front running (it stops by 5)
    t2 = 2 * float(dictionary(collapse_result / "constant" / "column")["timeScale"])
    mid = min((t.name for t in FoamCase(collapse_result)), key=lambda name: abs(float(name) - t2))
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


# --- local or non-local (issue 13, part 4) ----------------------------------------------------------
# The verdict comes from the trade study's thresholds (ektfoam nonlocal-trade); here it is checked
# against a fresh non-local solve at the case's own material, angle and depth, and the depth against
# the mesh written in the case (blockMeshDict h: the layer depth, exact for cell centroids).

def _direct_velocity_error(case, h):
    """Largest local-vs-non-local velocity error at the case's material, angle and depth (fresh solve)."""
    from ektfoam.non_local import Grains, incline_continued
    from ektfoam.non_local.trade import VELOCITY_METRICS, TradeResults, incline_errors

    g = Grains(0.7, 0.5, 1e-3, 2500.0)
    theta = float((case / "constant" / "slope").read_text().split("theta")[1].split(";")[0])
    prof = incline_continued(g, theta, h, TradeResults.load().base)
    e = incline_errors(g, prof)
    return max(abs(e[m]) for m in VELOCITY_METRICS)


def _depth_from_mesh(case):
    from ektfoam.cases.read import dictionary

    return float(dictionary(case / "system" / "blockMeshDict")["h"])


@pytest.mark.parametrize("tolerance", [0.1, 0.01])
def test_advise_thick_layer_local_enough_at_10_percent(inclined_result, tolerance):
    from ektfoam.non_local import Grains, JohnsonJackson, hstop_linear

    a = advise(inclined_result, nonlocal_tolerance=tolerance)
    nl = a.non_local
    h = _depth_from_mesh(inclined_result)
    assert nl["depth_d"] == pytest.approx(h / 1e-3, rel=1e-6)
    hs = hstop_linear(Grains(0.7, 0.5, 1e-3, 2500.0), 25.0, JohnsonJackson(1.0, 0.7)).h_stop
    assert nl["h_over_hstop"] == pytest.approx(h / hs, rel=1e-6)
    # the verdict from the thresholds = the verdict of a direct solve at this depth
    direct = _direct_velocity_error(inclined_result, h)
    assert nl["needed"] is (direct > tolerance)
    if tolerance == 0.1:  # 20 d at 25 deg: the local model is enough for 10 %
        assert nl["needed"] is False and "local model (granularMuI) is enough" in nl["verdict"]
    else:
        assert nl["needed"] is True and any("h_stop" in r for r in nl["reasons"])
    assert "local or non-local" in format_advice(a)


@pytest.fixture(scope="module")
def thin_inclined_result(openfoam, repo_root, tmp_path_factory):
    """The inclined-plane tutorial at 2 d (1.2 h_stop at 25 deg), 16 cells: a local run of a thin layer."""
    from ektfoam.cases.clone import set_entries

    case = tmp_path_factory.mktemp("advise") / "thinLayer"
    shutil.copytree(repo_root / "tutorials" / "inclinedPlane" / "pimpleFoam", case)
    set_entries(case / "system" / "blockMeshDict", {"h": 0.002, "ny": 16})
    # the tutorial's rule: pMin about half the top cell's hydrostatic pressure (0.78 Pa here)
    set_entries(case / "constant" / "transportProperties", {"granularMuICoeffs/pMin": 0.4})
    # so coarse and thin a local layer is off Bagnold by 2.7 % RMS (surface 9 %, mean 3.1 %,
    # pressure 0.74 %, measured): the tutorial's own check, loosened; advise is what is tested here
    set_entries(
        case / "system" / "ektValidation",
        {"profileRms": 0.05, "surfaceVelocity": 0.15, "meanVelocity": 0.05, "pressureRms": 0.01},
    )
    proc = subprocess.run(["./Allrun"], cwd=case, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    return case


def test_advise_thin_layer_near_hstop_needs_nonlocal(thin_inclined_result):
    a = advise(thin_inclined_result)  # default tolerance 10 %
    nl = a.non_local
    assert nl["tolerance"] == 0.1
    assert nl["depth_d"] == pytest.approx(2.0, rel=1e-6)
    assert nl["needed"] is True and "non-local model (granularEKT) is needed" in nl["verdict"]
    # the reasons name the depth in h_stop and the wall (all of a 2 d layer is base boundary layer)
    assert any("h_stop" in r and "2 d" in r for r in nl["reasons"])
    assert nl["wall_fraction"] == 1.0 and any("of a wall" in r for r in nl["reasons"])
    assert _direct_velocity_error(thin_inclined_result, 0.002) > 0.1
    text = format_advice(a)
    assert "FAIL" in text and "granularEKT" in text


def test_advise_without_slope_cannot_tell_hstop(plane_shear_result):
    a = advise(plane_shear_result)
    nl = a.non_local
    assert nl["theta"] is None
    # two walls 40 mm apart: the depth from the nearest wall is half the gap, 20 d
    assert nl["depth_d"] == pytest.approx(20.0, rel=1e-6)
    assert any("nearness to h_stop cannot be told" in f["text"] for f in nl["facts"])


def test_advise_refuses_a_tolerance_the_study_lacks(plane_shear_result):
    with pytest.raises(ValueError, match="--nonlocal-tolerance"):
        advise(plane_shear_result, nonlocal_tolerance=0.2)
    r = subprocess.run([sys.executable, "-m", "ektfoam.cli", "advise", str(plane_shear_result),
                        "--nonlocal-tolerance", "0.2"], capture_output=True, text=True)
    assert r.returncode == 2 and "--nonlocal-tolerance" in r.stderr and "0.01, 0.05, 0.1" in r.stderr


def test_advise_column_collapse_at_rest_counts_the_cap(collapse_result):
    """At the end the heap is at rest and advise says how much of it the cap holds (issue 22
    noted that it said "0 cells at rest (I = 0)" about a static heap). The tutorial's law has the
    well-posed low-I branch (BarkerGray), whose viscosity mu p/(rho gammaDot) stays below the cap
    at the ~1e-4 1/s the projection leaves in a static heap: the branch, not the cap, holds it
    (0-0.5 % of the granular cells at the cap at 16-24 cells, measured; 21 % without the branch,
    78 % under the predictor-free scheme). The count itself is tested where every cell is capped
    (test_advise_counts_cap_cells)."""
    a = advise(collapse_result)
    assert a.regularisation["kind"] == "cap"
    assert 0 <= a.regularisation["cells_at_cap"] < 0.05 * a.granular_cells
    assert f"{a.regularisation['cells_at_cap']} held static at the cap" in format_advice(a)
