"""The non-local column collapse (issue 23): tutorials/nonLocal/columnCollapse, the planar collapse
of tutorials/columnCollapse with granularEKT as the granular phase and a Johnson-Jackson bed, at
its default 24 cells (a = 1, to 24 sqrt(H0/g); 45 s). At 16 cells the free surface's one-cell
layer displaces 0.203 % of the volume over the last half (the check's 0.2 %), as the local
model's does (docs/rest.md): 24 is the coarsest mesh the tutorials rest on.

- its own validation passes: the deposit against the experiments' bands and every rest check of
  issue 22 (kinetic energy, displaced volume, interior speed, pressure in the deep cells and per
  column);
- the runout lies inside the experiments' own range at a = 1, Lube et al. 2005 (1.2) to
  Lajeunesse et al. 2005 (1.8), without the validation's widening (the local model gives 1.80 at
  16 cells, 1.825 at 24);
- the overlay leaves nothing behind: Allclean restores the folder to its own three files.
"""
from __future__ import annotations

import json
import shutil
import subprocess
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
OWN = {"Allrun", "Allclean", "README.md", "constant/transportProperties", "0.orig/U", "0.orig/Theta"}


def _files(case: Path) -> set[str]:
    return {str(p.relative_to(case)) for p in case.rglob("*") if p.is_file()}


def test_nonlocal_collapse_comes_to_rest(openfoam, tmp_path, record_property):
    root = tmp_path / "tutorials"
    shutil.copytree(REPO / "tutorials" / "columnCollapse", root / "columnCollapse",
                    ignore=shutil.ignore_patterns("log.*", "validation", "[1-9]*", "0", "processor*"))
    case = root / "nonLocal" / "columnCollapse"
    shutil.copytree(REPO / "tutorials" / "nonLocal" / "columnCollapse", case,
                    ignore=shutil.ignore_patterns("log.*", "validation", "[1-9]*", "0", "processor*"))
    assert _files(case) <= OWN, _files(case) - OWN
    proc = subprocess.run(["./Allrun"], cwd=case, capture_output=True, text=True, timeout=1200)
    print(proc.stdout[-3000:])
    assert proc.returncode == 0, proc.stdout[-4000:] + proc.stderr[-2000:]
    assert "transportModel  granularEKT;" in (case / "constant" / "transportProperties").read_text()
    assert "granularEKT nu1" in (case / "log.granularInterFoam").read_text()
    rows = json.loads((case / "validation" / "results.json").read_text())
    record_property("checks", rows)
    assert rows and all(r["passed"] for r in rows), [r for r in rows if not r["passed"]]
    runout = next(r for r in rows if r["quantity"].startswith("runout (L - L0)/L0"))["simulated"]
    print(f"non-local collapse, a = 1, 24 cells: runout {runout:.4f} L0")
    assert "interfaceStrain phase" in (case / "log.granularInterFoam").read_text()
    assert 1.2 <= runout <= 1.8
    subprocess.run(["./Allclean"], cwd=case, capture_output=True, text=True, check=True)
    assert _files(case) <= OWN, _files(case) - OWN
