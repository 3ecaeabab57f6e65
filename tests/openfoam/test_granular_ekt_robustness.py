"""granularEKT from rest with one part of the Theta equation off, on refined meshes, in interFoam.

Issue 13 asks for static zones without a NaN and for refusals with a message; issue 15 for
0 signals and 0 NaN. These runs used to end in SIGFPE (docs/non-local.md, "Robustness"):

- ``conduction off`` (the local balance: a cell that does not shear gets Theta -> ThetaMin):
  every setting ends without a signal or NaN in a steady flow whose bulk stress ratio is
  tan(theta) (the exact balance of a steady uniform layer, independent of the model);
- ``ddtTheta off`` (quasi-steady Theta, a symmetric matrix): the tutorial's asymmetric Theta
  solver is refused at read time with the symmetric one to write; with PCG/DIC every setting
  ends without a signal or NaN (steady, or at the end of a short run on 256 cells);
- the tutorials refined 4x (256 cells) at their own maximum step run from rest (both models);
- granularEKT as the granular phase of interFoam is refused at read time (single-phase only).
"""
from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent / "cases"))
import nonlocal_helpers as nh

REPO = Path(__file__).resolve().parents[2]
THETA = 25.0
#: what OpenFOAM's SIGFPE handler prints (its start-up banner says "sigFpe : Enabling ...")
SIGNAL = "sigFpe::sigHandler"


def _no_signal(proc, case: Path) -> str:
    out = proc.stdout + proc.stderr
    assert SIGNAL not in out and proc.returncode >= 0, out[-3000:]
    assert proc.returncode == 0, f"exit {proc.returncode} in {case}:\n{out[-3000:]}"
    return out


def _finite(case: Path, t: str, fields=("U", "p", "nu", "Theta", "nuEKT", "muEKT")) -> None:
    for f in fields:
        v = nh.internal(case, t, f)
        assert np.isfinite(v).all(), f"{f} at {t} has NaN/Inf"


def _set_theta_solver(case: Path, solver: str, preconditioner: str) -> None:
    fs = case / "system" / "fvSolution"
    text = fs.read_text()
    i = text.index("    Theta\n")
    j = text.index("}", i)
    block = text[i:j]
    new = block.replace("solver          PBiCGStab;", f"solver          {solver};") \
               .replace("preconditioner  DILU;", f"preconditioner  {preconditioner};")
    assert new != block
    fs.write_text(text[:i] + new + text[j:])


def _fixed_step(case: Path, dt: float, end: float | None = None) -> None:
    cd = case / "system" / "controlDict"
    nh.set_entry(cd, "adjustTimeStep", "no")
    nh.set_entry(cd, "deltaT", repr(dt))
    if end is not None:
        nh.set_entry(cd, "endTime", repr(end))


def _steady_sooner(case: Path) -> None:
    """Stop when the mean velocity changes by < 1e-4 m/s per second (the tutorial: 1e-5)."""
    nh.set_entry(case / "system" / "controlDict", "tolerance", "1e-4")


def _bulk_mu(case: Path, t: str) -> np.ndarray:
    """muEKT more than 5 d from the base and the surface (outside the boundary layers and the
    free-surface cells, where the discrete stress ratio departs from tan(theta) by up to 5e-2 on
    32 cells)."""
    y = nh.internal(case, "0", "C").reshape(-1, 3)[:, 1]
    mu = nh.internal(case, t, "muEKT")
    h = 0.02
    return mu[(y > 5e-3) & (y < h - 5e-3)]


# conduction off: (id, cells, fixed step or None (the tutorial's adjustable step), extra coeffs)
CONDUCTION_OFF = [
    ("64cells_fixed1e-3", 64, 1e-3, {}),            # the case of the issue
    ("32cells_tutorialStep", 32, None, {}),
    ("32cells_fixed2e-3_2passes_EKTtable", 32, 2e-3, {"nThetaIter": "2", "law": "EKTtable"}),
]


@pytest.mark.parametrize("name, ny, dt, extra", CONDUCTION_OFF, ids=[c[0] for c in CONDUCTION_OFF])
def test_conduction_off_from_rest_reaches_a_steady_flow(openfoam, tmp_path, name, ny, dt, extra):
    c = nh.make_case(tmp_path / name, theta=THETA, h=0.02, ny=ny)
    tp = c / "constant" / "transportProperties"
    nh.set_entry(tp, "conduction", "off")
    for k, v in extra.items():
        nh.set_entry(tp, k, v)
    if dt is not None:
        _fixed_step(c, dt)
    _steady_sooner(c)
    _no_signal(nh.run(["pimpleFoam"], c, check=False), c)
    t = nh.times(c)[-1]
    assert float(t) < 59, f"not steady before the end time (last {t})"
    _finite(c, t)
    # a steady uniform layer: shear stress / pressure = tan(theta) at every depth, whatever the
    # rheology (the momentum balance); the local model reaches it in the bulk
    mu = _bulk_mu(c, t)
    err = float(np.max(np.abs(mu - math.tan(math.radians(THETA)))))
    print(f"conduction off, {name}: steady at {t} s, bulk |mu - tan theta| <= {err:.2e}")
    assert err <= 1e-3


def test_ddt_theta_off_refuses_an_asymmetric_solver(openfoam, tmp_path):
    c = nh.make_case(tmp_path / "ddtOffDILU", ny=8, end_time=0.001)
    nh.set_entry(c / "constant" / "transportProperties", "ddtTheta", "off")
    proc = nh.run(["pimpleFoam"], c, check=False)
    out = proc.stdout + proc.stderr
    assert proc.returncode > 0 and SIGNAL not in out
    assert "symmetric" in out and "preconditioner DILU" in out and "DIC" in out, out[-2000:]
    assert "Time = " not in out, "refused only after the first step"


def test_ddt_theta_on_refuses_a_symmetric_solver(openfoam, tmp_path):
    c = nh.make_case(tmp_path / "ddtOnPCG", ny=8, end_time=0.001)
    _set_theta_solver(c, "PCG", "DIC")
    proc = nh.run(["pimpleFoam"], c, check=False)
    out = proc.stdout + proc.stderr
    assert proc.returncode > 0 and SIGNAL not in out
    assert "asymmetric" in out and "solver PCG" in out and "PBiCGStab" in out, out[-2000:]


# ddtTheta off with PCG/DIC: (id, cells, fixed step or None, end time or None (steady), coeffs)
DDT_OFF = [
    ("64cells_fixed1e-3", 64, 1e-3, None, {}),
    ("32cells_fixed2e-3_2passes", 32, 2e-3, None, {"nThetaIter": "2"}),
    ("256cells_fixed2.5e-4_0.3s", 256, 2.5e-4, 0.3, {}),   # the case of the issue (SIGFPE at 0.01 s)
]


@pytest.mark.parametrize("name, ny, dt, end, extra", DDT_OFF, ids=[c[0] for c in DDT_OFF])
def test_ddt_theta_off_from_rest_runs(openfoam, tmp_path, name, ny, dt, end, extra):
    c = nh.make_case(tmp_path / name, theta=THETA, h=0.02, ny=ny, end_time=end,
                     write_interval=end)
    tp = c / "constant" / "transportProperties"
    nh.set_entry(tp, "ddtTheta", "off")
    for k, v in extra.items():
        nh.set_entry(tp, k, v)
    _set_theta_solver(c, "PCG", "DIC")
    if dt is not None:
        _fixed_step(c, dt)
    if end is None:
        _steady_sooner(c)
    _no_signal(nh.run(["pimpleFoam"], c, check=False), c)
    t = nh.times(c)[-1]
    _finite(c, t)
    U = nh.internal(c, t, "U").reshape(-1, 3)
    if end is None:
        assert float(t) < 59, f"not steady before the end time (last {t})"
        # quasi-steady Theta changes the transient only: the steady state is the one of
        # `ektfoam nonlocal-incline` (the mesh table of docs/non-local.md: u RMS 2.2 % of u(h)
        # at 16 cells, 0.58 % at 32, 0.14 % at 64)
        from ektfoam.validation import nonlocal_incline as v

        case = v.read_case(c)
        e = v.errors(case, v.reference(case))
        print(f"ddtTheta off, {name}: steady at {t} s, u RMS {e['u']:.2e} of u(h), Theta RMS {e['T']:.2e}")
        assert e["u"] <= 0.01 and e["T"] <= 0.05
    else:
        # normal velocity: what the pressure-velocity coupling leaves (the flux is zero)
        print(f"ddtTheta off, {name}: t = {t} s, u(h) = {U[-1, 0]:.4f} m/s, |Uy| <= {abs(U[:, 1]).max():.1e}")
        assert abs(U[2:-2, 1]).max() < 1e-2
        assert 0 < U[-1, 0] < 1.1


@pytest.mark.parametrize("model", ["nonlocal", "local"])
def test_refined_mesh_runs_at_the_tutorial_step(openfoam, tmp_path, model):
    """256 cells (4x the tutorial), from rest, the tutorial's own maxDeltaT 1e-3 s, 0.5 s: used
    to end in SIGFPE in both models (Courant number 1e146) with 2 pressure correctors."""
    if model == "nonlocal":
        c = nh.make_case(tmp_path / model, theta=THETA, h=0.02, ny=256, end_time=0.5, write_interval=0.5)
    else:
        from ektfoam.studies.extremes import inclined_plane_case

        c = inclined_plane_case(tmp_path / model, THETA, ny=256, end_time=0.5,
                                controls={"maxDeltaT": 1e-3, "writeInterval": 0.5})
    proc = nh.run(["pimpleFoam"], c, check=False)
    _no_signal(proc, c)
    t = nh.times(c)[-1]
    assert abs(float(t) - 0.5) < 1e-9
    _finite(c, t, ("U", "p", "nu"))
    U = nh.internal(c, t, "U").reshape(-1, 3)
    print(f"{model}, 256 cells: u(h) at 0.5 s = {U[-1, 0]:.4f} m/s, |Uy| <= {abs(U[:, 1]).max():.1e}")
    assert abs(U[2:-2, 1]).max() < 1e-2
    assert 0 < U[-1, 0] < 1.1


def test_interfoam_granular_phase_is_refused(openfoam, tmp_path):
    import shutil

    src = REPO / "tutorials" / "inclinedPlane" / "interFoam"
    c = tmp_path / "interFoam"
    shutil.copytree(src, c, ignore=shutil.ignore_patterns("log.*", "validation", "[1-9]*", "processor*"))
    tp = c / "constant" / "transportProperties"
    text = tp.read_text()
    assert "transportModel  granularMuI;" in text
    tp.write_text(text.replace("transportModel  granularMuI;", "transportModel  granularEKT;")
                  .replace("regularisation  cap;", "regularisation  none;")
                  .replace("        nuMax           1e-2;", "").replace("        nuMin           1e-7;", ""))
    proc = nh.run(["./Allrun"], c, check=False, timeout=600, log="Allrun")
    log = (c / "log.interFoam").read_text() if (c / "log.interFoam").exists() else ""
    out = proc.stdout + proc.stderr + log
    assert proc.returncode > 0
    assert SIGNAL not in out
    assert "single-phase only" in out and "granularMuI" in out, out[-3000:]
