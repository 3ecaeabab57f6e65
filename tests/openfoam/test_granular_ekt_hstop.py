"""h_stop of granularEKT against ektfoam.non_local.hstop_linear, bracketed by runs: the tutorial
tutorials/nonLocal/hstop run as it stands (its Allrun and `ektfoam validate`).

At two angles (25 and 22 deg; e_n 0.7, mu_p 0.5, Johnson-Jackson base phi' 1, e_w 0.7) a layer
0.9 h_stop deep, started from rest with Theta = 1e-4 m2/s2, decelerates to the creep of the Theta
floor (nu_eff = K d p/(rho ThetaMin^1/2), ThetaMin 1e-14 set by the Allrun: mean velocity below
1e-3 of the flowing layer's), and a layer 1.1 h_stop deep reaches a steady flowing state (within a
factor 2 of the steady Python solution at that depth): the model's h_stop lies within 10 % of the
closed form. At least 5 cells per grain diameter and 32 cells (with 2.5 per d the 22 deg layer
still flowed at 0.9 h_stop; with 16 cells a 25 deg layer of e_n 0.8 did).
"""
from __future__ import annotations

import json
import shutil
import subprocess
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]


def test_hstop_tutorial_brackets_hstop(openfoam, tmp_path, record_property):
    root = tmp_path / "nonLocal"
    for name in ("inclinedPlane", "hstop"):
        shutil.copytree(REPO / "tutorials" / "nonLocal" / name, root / name,
                        ignore=shutil.ignore_patterns("run_*", "validation", "log.*"))
    proc = subprocess.run(["./Allrun"], cwd=root / "hstop", capture_output=True, text=True, timeout=1800)
    print(proc.stdout[-3000:])
    assert proc.returncode == 0, proc.stdout[-4000:] + proc.stderr[-2000:]
    rows = json.loads((root / "hstop" / "validation" / "results.json").read_text())
    record_property("checks", rows)
    assert rows and all(r["passed"] for r in rows)
    ratios = [r for r in rows if "/ u_mean" in r["quantity"]]
    assert len(ratios) == 2 and all(r["error"] <= 1e-3 for r in ratios)
    assert (root / "hstop" / "validation" / "nonLocalHstop_history.png").is_file()
