"""OpenFOAM-muI's column collapse as ektFoam cases (tutorials/peerComparison, docs/freeSurface.md).

The peer's code is not needed: its two tutorials were converted by ``ektfoam convert-muI``
(fixtures in tests/python/cases/fixtures/openfoam_muI) and its own runs measured once; those
numbers are the references (peerReference.json, peer_muIreg.json). Checked here: the converted
muI case runs to the end through the tutorial's Allrun and its checks (front and deposit height
within 2 % of the peer's, no more time steps, no faster air over the deposit); the converted
muIreg case (JopForterrePouliquen + mu_inf + BarkerGray) runs to the end, front and height
within 2 %, no more steps. Also: the peer's keywords pasted into granularMuICoeffs are refused
with the replacement of each, and near misses get a "did you mean".
"""
from __future__ import annotations

import json
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent / "cases"))
import granular_helpers as gh  # noqa: E402

from ektfoam.cases.clone import clone_case  # noqa: E402
from ektfoam.studies.peer_comparison import check, metrics  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
TUTORIAL = ROOT / "tutorials" / "peerComparison"
FIXTURES = ROOT / "tests" / "python" / "cases" / "fixtures" / "openfoam_muI"


def test_tutorial_matches_the_peer(openfoam, tmp_path):
    case = clone_case(TUTORIAL, tmp_path / "muI")
    proc = subprocess.run(["./Allrun"], cwd=case, capture_output=True, text=True, timeout=1200)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-2000:]
    assert "FAIL" not in proc.stdout and proc.stdout.count("PASS") == 4, proc.stdout
    assert (case / "1").is_dir()


def test_converted_muIreg_runs_and_matches_the_peer(openfoam, tmp_path):
    case = clone_case(TUTORIAL, tmp_path / "muIreg")
    shutil.copy(FIXTURES / "muIreg.converted.transportProperties", case / "constant" / "transportProperties")
    proc = subprocess.run(["./Allrun"], cwd=case, capture_output=True, text=True, timeout=1200)
    # the tutorial's own checks are the muI references: run, then check against muIreg's
    assert (case / "1").is_dir(), proc.stdout[-3000:] + proc.stderr[-2000:]
    assert "BarkerGray" in (case / "log.interFoam").read_text()
    ref = json.loads((FIXTURES / "peer_muIreg.json").read_text())
    rows = {q: (v, r, ok) for q, v, r, _, ok in check(metrics(case), ref, ref["rel_tol"])}
    for q in ("front", "height", "steps"):
        assert rows[q][2], (q, rows[q])


PEER_COEFFS = "mus 0.38; mud 0.65; I0 0.3; dg 0.8e-3; rhog 1575; nuMax 1e3; nuMin 1e-5; pMin 1;"


def _ekteval_fails(tmp_path: Path, body: str) -> str:
    case = tmp_path / "peer"
    (case / "system").mkdir(parents=True)
    (case / "constant").mkdir()
    shutil.copy(gh.CASES / "cavity" / "system" / "controlDict", case / "system" / "controlDict")
    (case / "constant" / "transportProperties").write_text(
        "FoamFile { version 2.0; format ascii; class dictionary; object transportProperties; }\n"
        f"transportModel granularMuI;\ngranularMuICoeffs {{ {body} }}\n")
    proc = gh.ekteval(case, check=False)
    assert proc.returncode != 0, proc.stdout
    return " ".join((proc.stdout + proc.stderr).split())


def test_peer_coefficients_pasted(openfoam, tmp_path):
    msg = _ekteval_fails(tmp_path, PEER_COEFFS + " rho 1575;")
    for frag in ["OpenFOAM-muI", "'mus' -> mu_s", "'mud' -> mu_2", "'I0' -> I_0", "'dg' -> d", "'rhog' -> rho_p",
                 "ektfoam convert-muI"]:
        assert frag in msg, (frag, msg)
    assert "Missing required entry 'law'" not in msg


@pytest.mark.parametrize(
    ("typo", "hint"),
    [("nuMaxx 10;", "'nuMaxx': did you mean 'nuMax'"), ("tolerence 1e-6;", "'tolerence': did you mean 'tolerance'"),
     ("Mu_p 0.5;", "'Mu_p': did you mean 'mu_p'"), ("I0 0.3;", "'I0': did you mean I_0"),
     ("alphaSmall 0.1; interface mixture;", "Unknown keyword(s) 1(alphaSmall)")],
)
def test_near_misses(openfoam, tmp_path, typo, hint):
    body = ("d 1e-3; rho_p 2500; rho 1500; law EKTtable; e_n 0.7; mu_p 0.5; regularisation cap; nuMax 10; "
            f"nuMin 1e-5; {typo}")
    if typo.startswith("Mu_p"):
        body = body.replace(" mu_p 0.5;", "")
    msg = _ekteval_fails(tmp_path, body)
    assert hint in msg, msg
