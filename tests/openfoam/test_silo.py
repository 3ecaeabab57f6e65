"""tutorials/silo (issue 24): a flat-bottomed planar silo discharging through a slot orifice.

The tutorial as shipped (D = 20 d, W = 100 d, 10 cells across the orifice: 2 d cells), run by
its Allrun: it validates (the fill, the run past the steady window, the rate steady to 2 % over
15 .. 60 % drained, the static corner at rest); filled to 1.0 W instead of 1.5 W the rate is the
same to 2 % (the hourglass, not the clepsydra: Janssen's saturation; measured 0.13 %); on 2
processes the same to 1e-4 (measured 4.6e-6: p_rgh is solved to relTol 0.05 with a DIC
preconditioner that is per processor in parallel, so the iterates differ by the solver's own
tolerance, not by a lost coupling).
"""
from __future__ import annotations

import json
import subprocess
from pathlib import Path

import pytest

from ektfoam.cases.clone import clone_case
from ektfoam.validation import silo

TUTORIAL = Path(__file__).resolve().parents[2] / "tutorials" / "silo"


def _run(dst: Path, *options: str) -> tuple[Path, dict]:
    case = clone_case(TUTORIAL, dst)
    proc = subprocess.run(["./Allrun", *options], cwd=case, capture_output=True, text=True, timeout=1200)
    results = case / "validation" / "results.json"
    assert results.exists(), proc.stdout[-3000:] + proc.stderr[-2000:]
    rows = {r["quantity"]: r for r in json.loads(results.read_text())}
    return case, rows


@pytest.fixture(scope="module")
def shipped(openfoam, tmp_path_factory):
    return _run(tmp_path_factory.mktemp("silo") / "shipped")


def test_the_silo_validates(shipped):
    case, rows = shipped
    assert all(r["passed"] for r in rows.values()), rows
    q = rows[silo.RATE]["simulated"]
    # Beverloo's form with the published range of k (1 .. 3): C of order one, not a clepsydra's
    s = silo.read_silo(case)
    for k in (1.0, 3.0):
        C = q / ((s.g ** 0.5) * (s.D - k * s.d) ** 1.5)
        assert 0.5 < C < 3, (k, C)
    assert (case / "validation" / "silo_discharge.png").stat().st_size > 10_000


def test_the_rate_does_not_depend_on_the_fill(shipped, tmp_path):
    _, rows = shipped
    _, low = _run(tmp_path / "fill1", "-fill", "1.0")
    q, q_low = (r[silo.RATE]["simulated"] for r in (rows, low))
    assert abs(q_low / q - 1) <= 0.02, (q, q_low)


def test_parallel_gives_the_serial_rate(shipped, tmp_path):
    _, rows = shipped
    _, par = _run(tmp_path / "parallel", "-parallel")
    q, q_par = (r[silo.RATE]["simulated"] for r in (rows, par))
    assert abs(q_par / q - 1) <= 1e-4, (q, q_par)


def test_the_axisymmetric_silo_discharges_steadily(openfoam, tmp_path):
    """The wedge (a circular orifice) at the CI size, 4 cells across D (5 d cells, too coarse for
    the corner's rest: that row is not asserted here): the fill, the rate steady to 2 %, and a
    Beverloo constant of order one for the 5/2 law (the wedge's volume counted once, not as a
    planar slab: a slot's formula would be off by orders of magnitude)."""
    case, rows = _run(tmp_path / "wedge", "-geometry", "axisymmetric", "-cells", "4")
    for q in ("fill: grains in the silo at t = 0 [m3]", "fill drained at the end", silo.RATE):
        assert rows[q]["passed"], rows[q]
    s = silo.read_silo(case)
    assert s.axisymmetric and s.exponent == 2.5
    C = rows[silo.RATE]["simulated"] / (s.g**0.5 * s.D**2.5)
    assert 0.3 < C < 1.5, C


def test_bad_orifice_stops_allrun(openfoam, tmp_path):
    case = clone_case(TUTORIAL, tmp_path / "bad")
    for opts, words in ((["-orifice", "3"], ["orifice = 3", "-orifice", "clogs"]),
                        (["-orifice", "90"], ["width = 100", "orifice = 90", "2.5 orifice"]),
                        (["-cells", "7"], ["cells = 7", "must be even"]),
                        (["-geometry", "conical"], ["geometry = conical", "-geometry", "planar or axisymmetric"])):
        proc = subprocess.run(["./Allrun", *opts], cwd=case, capture_output=True, text=True, timeout=60)
        assert proc.returncode == 1, (opts, proc.stdout, proc.stderr)
        line = proc.stderr.strip().splitlines()[-1]
        assert all(w in line for w in words), (opts, line)
    assert not (case / "constant" / "polyMesh").exists()   # nothing run
