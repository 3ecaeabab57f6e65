"""granularEKT in parallel and across a restart (tutorials/nonLocal/inclinedPlane, 32 cells, a
0.4 s transient from rest, binary output, linear solvers converged to 1e-14):

- mpirun -np 2 (simple decomposition across the column) = serial to 1e-8 relative on U, Theta,
  nuEKT, muEKT and nu;
- a run stopped at 0.2 s and restarted from the written time = the uninterrupted run (1e-12).
"""
from __future__ import annotations

import shutil
import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent / "cases"))
import nonlocal_helpers as nh  # noqa: E402

FIELDS = ("U", "Theta", "nuEKT", "muEKT", "nu")
END = 0.4


def _case(dst: Path) -> Path:
    c = nh.make_case(dst, theta=25.0, h=0.02, ny=32, end_time=END, write_interval=END / 2)
    cd = c / "system" / "controlDict"
    nh.set_entry(cd, "writeFormat", "binary")
    nh.set_entry(cd, "writePrecision", "17")
    text = cd.read_text()
    cd.write_text(text[:text.index("functions")] + "functions {}\n")
    fs = c / "system" / "fvSolution"
    text = fs.read_text()
    text = text.replace("tolerance       1e-10;\n        relTol          0.01;", "tolerance 1e-14;\n relTol 0;")
    text = text.replace("tolerance       1e-12;", "tolerance       1e-14;")
    fs.write_text(text)
    return c


def _setup_only(src: Path, names: list[str]) -> list[str]:
    """shutil.copytree ignore: result times, logs, processor folders."""
    out = []
    for n in names:
        try:
            if float(n) > 0:
                out.append(n)
        except ValueError:
            if n.startswith(("log.", "processor")):
                out.append(n)
    return out


def _rel(a: np.ndarray, b: np.ndarray) -> float:
    return float(np.max(np.abs(a - b)) / np.max(np.abs(b)))


@pytest.fixture(scope="module")
def serial(tmp_path_factory):
    c = _case(tmp_path_factory.mktemp("serial") / "case")
    nh.run(["pimpleFoam"], c)
    return c


def test_parallel_equals_serial(openfoam, serial, tmp_path):
    c = tmp_path / "parallel"
    shutil.copytree(serial, c, ignore=_setup_only)
    shutil.rmtree(c / "0")
    shutil.copytree(c / "0.orig", c / "0")
    nh.run(["postProcess", "-func", "writeCellCentres", "-time", "0"], c)
    nh.run(["decomposePar"], c)
    nh.run(["mpirun", "-np", "2", "pimpleFoam", "-parallel"], c, log="pimpleFoam")
    nh.run(["reconstructPar", "-latestTime"], c)
    t = nh.times(serial)[-1]
    assert abs(float(t) - END) < 1e-9 and nh.times(c)[-1] == t
    errs = {f: _rel(nh.internal(c, t, f), nh.internal(serial, t, f)) for f in FIELDS}
    print("parallel vs serial: " + ", ".join(f"{f} {e:.2e}" for f, e in errs.items()))
    assert max(errs.values()) <= 1e-8, errs


def test_restart_equals_uninterrupted(openfoam, serial, tmp_path):
    c = tmp_path / "restart"
    shutil.copytree(serial, c, ignore=_setup_only)
    shutil.rmtree(c / "0")
    shutil.copytree(c / "0.orig", c / "0")
    cd = c / "system" / "controlDict"
    nh.set_entry(cd, "endTime", repr(END / 2))
    nh.run(["pimpleFoam"], c)
    nh.set_entry(cd, "startFrom", "latestTime")
    nh.set_entry(cd, "endTime", repr(END))
    nh.run(["pimpleFoam"], c, log="pimpleFoam.restart")
    t = nh.times(serial)[-1]
    assert nh.times(c)[-1] == t
    errs = {f: _rel(nh.internal(c, t, f), nh.internal(serial, t, f)) for f in FIELDS}
    print("restart vs uninterrupted: " + ", ".join(f"{f} {e:.2e}" for f, e in errs.items()))
    assert max(errs.values()) <= 1e-12, errs
