#!/usr/bin/env python3
"""Cost per time step of granularEKT against granularMuI in interFoam: the planar column collapse.

``local`` is tutorials/columnCollapse (granularMuI, EKTtable with the well-posed branch),
``nonlocal`` tutorials/nonLocal/columnCollapse (granularEKT as the granular phase, a
Johnson-Jackson bed, ``interfaceStrain phase``), ``mixture`` the same with ``interfaceStrain
mixture`` (what the phase's interface strain rate costs). Both are prepared by their own Allrun (end time 0), then run by
granularInterFoam from rest for ``--steps`` steps of a fixed ``--dt`` (the same steps for all:
the column starts to fall), nothing written; the runs alternate (local, nonlocal, mixture,
local, ...) and the figure is the solver's final ``ExecutionTime`` (CPU), median over
``--repeats``, with the medians of the paired ratios nonlocal/local and nonlocal/mixture. The 1-min load average is recorded before each
run: the machine must be quiet for the figures to mean anything.

    . bin/ektfoam-env && python benchmarks/collapse_step_cost.py --cells 16 --steps 1000 \\
        --repeats 5 --json benchmarks/results/collapse_step_cost.json
"""

from __future__ import annotations

import argparse
import json
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "python" / "src"))

from ektfoam.cases.clone import set_entries  # noqa: E402


def prepare(work: Path, cells: int, steps: int, dt: float) -> dict[str, Path]:
    """Copies of both tutorials (the overlay beside its source), prepared, set to run ``steps``."""
    tut = work / "tutorials"
    for rel in ("bin", "columnCollapse", "nonLocal/columnCollapse"):
        shutil.copytree(ROOT / "tutorials" / rel, tut / rel,
                        ignore=shutil.ignore_patterns("log.*", "validation", "[1-9]*", "0", "processor*"))
    shutil.copytree(tut / "nonLocal" / "columnCollapse", tut / "nonLocal" / "columnCollapseMixture")
    tp = tut / "nonLocal" / "columnCollapseMixture" / "constant" / "transportProperties"
    text = tp.read_text()
    if "interfaceStrain phase;" not in text:
        raise SystemExit(f"{tp}: no 'interfaceStrain phase;' to switch to mixture")
    tp.write_text(text.replace("interfaceStrain phase;", "interfaceStrain mixture;"))
    set_entries(tut / "columnCollapse" / "constant" / "columnParameters", {"endTime": 0})
    cases = {"local": tut / "columnCollapse", "nonlocal": tut / "nonLocal" / "columnCollapse",
             "mixture": tut / "nonLocal" / "columnCollapseMixture"}
    for name, case in cases.items():
        proc = subprocess.run(["./Allrun", "-cells", str(cells)], cwd=case, capture_output=True, text=True)
        if not (case / "constant" / "column").is_file() or "\nTime = " in (case / "log.granularInterFoam").read_text():
            raise SystemExit(f"{name}: Allrun did not prepare the case:\n{proc.stdout[-2000:]}{proc.stderr[-2000:]}")
        (case / "log.granularInterFoam").unlink()
        set_entries(case / "constant" / "column", {"endTime": steps * dt, "writeInterval": 10 * steps * dt})
        set_entries(case / "system" / "controlDict", {"adjustTimeStep": "no", "deltaT": dt})
    return cases


def solve(case: Path) -> float:
    proc = subprocess.run(["granularInterFoam", "-case", str(case)], capture_output=True, text=True)
    times = re.findall(r"^ExecutionTime = (\S+) s", proc.stdout, re.M)
    if proc.returncode != 0 or not times:
        raise SystemExit(f"{case}: granularInterFoam failed:\n{proc.stdout[-2000:]}{proc.stderr[-2000:]}")
    return float(times[-1])


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cells", type=int, default=16)
    ap.add_argument("--steps", type=int, default=1000)
    ap.add_argument("--dt", type=float, default=1e-4)
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--json", type=Path)
    a = ap.parse_args()
    with tempfile.TemporaryDirectory(prefix="collapse_cost_") as tmp:
        cases = prepare(Path(tmp), a.cells, a.steps, a.dt)
        runs: dict[str, list[float]] = {k: [] for k in cases}
        loads = []
        for _ in range(a.repeats):
            for name, case in cases.items():
                loads.append(os.getloadavg()[0])
                runs[name].append(solve(case))
    ratios = [n / loc for n, loc in zip(runs["nonlocal"], runs["local"])]
    cure = [n / m for n, m in zip(runs["nonlocal"], runs["mixture"])]
    out = {
        "cells": a.cells, "steps": a.steps, "dt": a.dt, "repeats": a.repeats,
        "cpu_s": {k: {"median": statistics.median(v), "min": min(v), "max": max(v)} for k, v in runs.items()},
        "ratio_nonlocal_local": {"median": statistics.median(ratios), "min": min(ratios), "max": max(ratios)},
        "ratio_phase_mixture": {"median": statistics.median(cure), "min": min(cure), "max": max(cure)},
        "load_1min": {"min": min(loads), "max": max(loads)},
    }
    print(f"{a.cells} cells, {a.steps} steps of {a.dt:g} s, {a.repeats} pairs (load {min(loads):.2f}-{max(loads):.2f})")
    for k, v in out["cpu_s"].items():
        print(f"  {k:8s} CPU {v['median']:.2f} s (min {v['min']:.2f}, max {v['max']:.2f})")
    r = out["ratio_nonlocal_local"]
    print(f"  nonlocal/local per step: {r['median']:.3f} (min {r['min']:.3f}, max {r['max']:.3f})")
    r = out["ratio_phase_mixture"]
    print(f"  interfaceStrain phase/mixture: {r['median']:.3f} (min {r['min']:.3f}, max {r['max']:.3f})")
    if a.json:
        a.json.write_text(json.dumps(out, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
