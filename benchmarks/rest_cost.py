#!/usr/bin/env python3
"""What the cure of issue 22 costs: the planar column collapse (a = 1) before and after.

``shipped`` is tutorials/columnCollapse as it was before issue 22 (interFoam, momentumPredictor
yes, nuMax 10, p_rgh to 1e-7, maxCo 0.5: the ``shipped`` variant of ``ektfoam rest-study``),
``predictorFree`` the first cure (interFoam without the predictor, maxCo 0.05, p_rgh to 1e-12),
``cure`` the tutorial as it is (granularInterFoam's projection, maxCo 0.1). For each mesh the
variants are cloned and prepared once, then their solver is run ``--repeats`` times, in turn
(shipped, predictorFree, cure, shipped, ...), one solver at a time; the figure is the solver's
own final ``ExecutionTime`` (CPU) and ``ClockTime`` (wall, 1 s resolution) and the wall time
measured here around the solver, with the median over the repeats and the median of the paired
ratios to shipped. The 1-min load average is
recorded before and after each mesh: the machine must be quiet (no other solver) for the
figures to mean anything.

    . bin/ektfoam-env && python benchmarks/rest_cost.py --cells 16 32 --repeats 3 \\
        --variants shipped cure --json benchmarks/results/rest_cost.json
    python benchmarks/rest_cost.py --cells 64 --repeats 1 --variants shipped cure \\
        --json benchmarks/results/rest_cost_64.json
"""

from __future__ import annotations

import argparse
import json
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "python" / "src"))

from ektfoam.cases.read import dictionary
from ektfoam.studies.rest_study import prepare

VARIANTS = ("shipped", "predictorFree", "cure")
SOLVERS = ("interFoam", "granularInterFoam")


def _setup(case: Path, cells: int, stub: Path) -> None:
    """The clone's Allrun up to the solver (mesh, fields, cell centres): the solver is a stub on
    PATH for this one call, so the Allrun's own set-up is what is timed against, not a copy."""
    env = dict(os.environ, PATH=f"{stub}:{os.environ['PATH']}")
    subprocess.run(
        ["./Allrun", "-cells", str(cells)],
        cwd=case,
        check=False,
        capture_output=True,
        text=True,
        env=env,
    )
    if (
        not (case / "constant" / "polyMesh" / "owner").is_file()
        or not (case / "0" / "C").is_file()
    ):
        raise RuntimeError(f"{case}: Allrun did not set the case up (see its log.*)")


def _solve(case: Path) -> dict[str, float]:
    """Rerun the case's solver from 0 in the prepared case; its CPU and clock time and the wall time."""
    app = str(dictionary(case / "system" / "controlDict")["application"])
    for d in case.iterdir():
        if d.is_dir() and re.fullmatch(r"[0-9.eE+-]+", d.name) and d.name != "0":
            subprocess.run(["rm", "-rf", str(d)], check=True)
    t0 = time.perf_counter()
    with open(case / f"log.{app}", "w") as log:
        subprocess.run([app], cwd=case, stdout=log, stderr=subprocess.STDOUT, check=True)
    wall = time.perf_counter() - t0
    text = (case / f"log.{app}").read_text()
    cpu, clock = re.findall(r"ExecutionTime = (\S+) s\s+ClockTime = (\S+) s", text)[-1]
    return {
        "cpu": float(cpu),
        "clock": float(clock),
        "wall": wall,
        "steps": text.count("\nTime = "),
    }


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cells", type=int, nargs="+", default=[16, 32])
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--json", type=Path, default=None)
    ap.add_argument("--variants", nargs="+", default=list(VARIANTS), choices=VARIANTS)
    args = ap.parse_args()
    variants = args.variants
    tutorial = ROOT / "tutorials" / "columnCollapse"
    out = []
    with tempfile.TemporaryDirectory(prefix="rest_cost_") as tmp:
        stub = Path(tmp) / "stub"
        stub.mkdir()
        for app in SOLVERS:
            (stub / app).write_text("#!/bin/sh\nexit 0\n")
            (stub / app).chmod(0o755)
        for n in args.cells:
            cases = {}
            for v in variants:
                cases[v] = prepare(tutorial, Path(tmp) / f"{v}_{n}", v)
                _setup(cases[v], n, stub)
            load0 = os.getloadavg()[0]
            runs: dict[str, list[dict[str, float]]] = {v: [] for v in variants}
            for _ in range(args.repeats):
                for v in variants:
                    runs[v].append(_solve(cases[v]))
            load1 = os.getloadavg()[0]
            row: dict = {"cells": n, "load_before": load0, "load_after": load1}
            for v in variants:
                for k in ("cpu", "clock", "wall"):
                    row[f"{v}_{k}"] = statistics.median(r[k] for r in runs[v])
                row[f"{v}_steps"] = runs[v][0]["steps"]
                row[f"{v}_runs"] = runs[v]
            base = variants[0]
            for v in variants[1:]:
                row[f"{v}/{base}_wall"] = statistics.median(c["wall"] / s["wall"] for s, c in zip(runs[base], runs[v]))
                row[f"{v}/{base}_cpu"] = statistics.median(c["cpu"] / s["cpu"] for s, c in zip(runs[base], runs[v]))
            out.append(row)
            parts = [f"{v} {row[f'{v}_steps']} steps, CPU {row[f'{v}_cpu']:.1f} s, wall {row[f'{v}_wall']:.1f} s"
                     for v in variants]
            ratios = [f"{v}/{base} wall {row[f'{v}/{base}_wall']:.2f}, CPU {row[f'{v}/{base}_cpu']:.2f}"
                      for v in variants[1:]]
            print(f"{n:3d} cells: " + " | ".join(parts) + " | " + "; ".join(ratios)
                  + f" (medians of {args.repeats} pairs) | 1-min load {load0:.2f} -> {load1:.2f}", flush=True)
    if args.json:
        args.json.write_text(json.dumps(out, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
