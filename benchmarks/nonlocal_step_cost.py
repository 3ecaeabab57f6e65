#!/usr/bin/env python3
"""Cost per time step of the non-local model (granularEKT) against the local one (granularMuI).

The same inclined column (25 deg, 2 cm deep, e_n 0.7, mu_p 0.5) run from rest for a fixed
number of steps by ``pimpleFoam`` with:

- ``local``: tutorials/inclinedPlane/pimpleFoam, granularMuI with the EKTtable law (the fast
  local default);
- ``nonlocal``: tutorials/nonLocal/inclinedPlane, granularEKT (Theta equation, Johnson-Jackson
  base), as the tutorial sets it;
- and, with ``--profile``, ``EKTtable``: granularEKT with the closures' law EKTtable instead of
  EKTdirect (it does not change the per-cell f1 inversion, so it should cost the same).

Where the time goes inside a step is measured with callgrind (instruction counts, not
seconds: see docs/non-local.md for the command and the breakdown). ``make_case`` also builds
the variants ``no-conduction`` and ``no-ddt`` (with a symmetric Theta solver), which used to end
in a floating-point exception from rest (docs/non-local.md, "Robustness"); they are not timed.

Runs alternate (A B C A B C ...) so that a change in the machine's load falls on every
variant alike; each row is the median of ``--repeats`` ``ExecutionTime`` (CPU) figures, and the
1-minute load average is recorded before every run (the benchmark's own serial runs add up to
1 to it on its own). A benchmark whose first run would start above ``--max-load`` is refused
unless ``--allow-load``.

    . bin/ektfoam-env && python benchmarks/nonlocal_step_cost.py [--cells 64 256] [--steps 2000]
        [--repeats 5] [--profile] [--json benchmarks/results/nonlocal_step_cost.json]
    python benchmarks/nonlocal_step_cost.py --instructions 200 [--cells 64 256]
        # callgrind instruction counts per step: the same ratio without the machine's noise
"""
from __future__ import annotations

import argparse
import json
import math
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
LOCAL = ROOT / "tutorials" / "inclinedPlane" / "pimpleFoam"
NONLOCAL = ROOT / "tutorials" / "nonLocal" / "inclinedPlane"
THETA, G, H = 25.0, 9.81, 0.02


def _slope(n: int) -> str:
    r = math.radians(THETA)
    yc = (n // 2 + 0.5) * H / n
    return (f"theta {THETA:.10g};\ng {G:.10g};\nSu ({G * math.sin(r):.10g} {-G * math.cos(r):.10g} 0);\n"
            f"pRefPoint ({H / 2:.10g} {yc:.10g} {H / 2:.10g});\npRefValue {G * math.cos(r) * (H - yc):.10g};\n")


def make_case(variant: str, n: int, steps: int, dst: Path) -> Path:
    from foamlib import FoamFile

    src = LOCAL if variant == "local" else NONLOCAL
    shutil.copytree(src, dst, ignore=shutil.ignore_patterns("[1-9]*", "0", "log.*", "validation", "processor*"))
    (dst / "constant" / "slope").write_text(_slope(n))
    bm = FoamFile(dst / "system" / "blockMeshDict")
    blocks = list(bm["blocks"])
    blocks[2] = [1, n, 1]
    bm["blocks"] = blocks
    cd = FoamFile(dst / "system" / "controlDict")
    with cd:
        # 1e-3 s on 64 cells (the tutorials' maxDeltaT), shrinking with the cell size: needed with
        # the 2 pressure correctors the tutorials had (SIGFPE at 1e-3 s on 256 cells, both models);
        # kept so that the cost per step stays comparable with the results measured then
        dt = 1e-3 * min(1.0, 64 / n)
        cd["adjustTimeStep"] = False
        cd["deltaT"] = dt
        cd["endTime"] = steps * dt
        cd["writeControl"] = "timeStep"
        cd["writeInterval"] = steps
        if "functions" in cd:
            del cd["functions"]
    tp = FoamFile(dst / "constant" / "transportProperties")
    with tp:
        if variant == "no-conduction":
            tp["granularEKTCoeffs", "conduction"] = False
        elif variant == "no-ddt":
            tp["granularEKTCoeffs", "ddtTheta"] = False
        elif variant == "EKTtable":
            tp["granularMuICoeffs", "law"] = "EKTtable"
    if variant == "no-ddt":
        # without transport the Theta matrix is symmetric: DILU is not a symmetric preconditioner
        fv = FoamFile(dst / "system" / "fvSolution")
        with fv:
            fv["solvers", "Theta", "solver"] = "PCG"
            fv["solvers", "Theta", "preconditioner"] = "DIC"
    shutil.copytree(dst / "0.orig", dst / "0")
    subprocess.run(["blockMesh"], cwd=dst, check=True, capture_output=True)
    return dst


def run_once(case: Path) -> tuple[float, int]:
    for t in case.iterdir():
        if t.is_dir() and re.fullmatch(r"[0-9.e+-]+", t.name) and t.name != "0":
            shutil.rmtree(t)
    with open(case / "log.pimpleFoam", "w") as log:
        subprocess.run(["pimpleFoam"], cwd=case, check=True, stdout=log, stderr=subprocess.STDOUT)
    text = (case / "log.pimpleFoam").read_text()
    cpu = float(re.findall(r"ExecutionTime = ([0-9.eE+-]+) s", text)[-1])
    steps = len(re.findall(r"^Time = ", text, flags=re.M))
    return cpu, steps


def instructions(case: Path, steps: int) -> float:
    """Instructions executed by pimpleFoam's main() (callgrind), a load-independent cost."""
    out = case / "callgrind.out"
    for t in case.iterdir():
        if t.is_dir() and re.fullmatch(r"[0-9.e+-]+", t.name) and t.name != "0":
            shutil.rmtree(t)
    from foamlib import FoamFile

    cd = FoamFile(case / "system" / "controlDict")
    dt = float(cd["deltaT"])
    with cd:
        cd["endTime"] = steps * dt
        cd["writeInterval"] = steps
    with open(case / "log.callgrind", "w") as log:
        subprocess.run(["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}", "pimpleFoam"],
                       cwd=case, check=True, stdout=log, stderr=subprocess.STDOUT)
    ann = subprocess.run(["callgrind_annotate", "--inclusive=yes", str(out)], check=True,
                         capture_output=True, text=True).stdout
    line = next(ln for ln in ann.splitlines() if "__libc_start_main" in ln)
    return float(line.split()[0].replace(",", ""))


def instruction_table(cells: list[int], steps: int, work: Path) -> dict[str, dict]:
    """Instructions per step of each model: (I(steps) - I(1))/(steps - 1), so that the set-up
    (mesh, fields, the EKTtable build) cancels."""
    out: dict[str, dict] = {}
    for n in cells:
        per: dict[str, float] = {}
        for v in ("local", "nonlocal"):
            case = make_case(v, n, steps, work / f"ir-{v}-{n}")
            per[v] = (instructions(case, steps) - instructions(case, 1)) / (steps - 1)
            print(f"  {n:5d} cells  {v:14s} {per[v] / 1e6:.3f} M instructions/step", flush=True)
        out[str(n)] = {"steps": steps, "instructions_per_step": per, "ratio": per["nonlocal"] / per["local"]}
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--cells", type=int, nargs="+", default=[64, 256])
    ap.add_argument("--steps", type=int, default=2000)
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--profile", action="store_true", help="also the granularEKT variants with one part off")
    ap.add_argument("--max-load", type=float, default=0.5)
    ap.add_argument("--allow-load", action="store_true", help="report runs that started above --max-load")
    ap.add_argument("--json", type=Path)
    ap.add_argument("--instructions", type=int, metavar="STEPS", default=0,
                    help="instead of timing: instructions per step under callgrind over STEPS steps "
                    "(load-independent; needs valgrind)")
    args = ap.parse_args(argv)
    if args.instructions:
        work = Path(tempfile.mkdtemp(prefix="ektfoam-nlcost-"))
        try:
            res = instruction_table(args.cells, args.instructions, work)
        finally:
            shutil.rmtree(work, ignore_errors=True)
        for n, r in res.items():
            print(f"{n:>6} cells: nonlocal/local = {r['ratio']:.3f} instructions per step")
        if args.json:
            args.json.parent.mkdir(parents=True, exist_ok=True)
            args.json.write_text(json.dumps({"command": " ".join(sys.argv), "instructions": res}, indent=1))
        return 0
    variants = ["local", "nonlocal"] + (["EKTtable"] if args.profile else [])
    work = Path(tempfile.mkdtemp(prefix="ektfoam-nlcost-"))
    results: dict[str, dict] = {}
    all_loads: list[float] = []
    try:
        for n in args.cells:
            cases = {v: make_case(v, n, args.steps, work / f"{v}-{n}") for v in variants}
            cpu: dict[str, list[float]] = {v: [] for v in variants}
            loads: list[float] = []
            for rep in range(args.repeats):
                for v in variants:
                    load = os.getloadavg()[0]
                    # the runs themselves keep one core busy (1-min load -> 1): the quiet-machine
                    # check is the load before the first run, the rest is recorded
                    if not all_loads and load > args.max_load and not args.allow_load:
                        print(f"refused: load {load:.2f} > {args.max_load} before {v} {n} cells "
                              f"(repeat {rep + 1}); rerun on a quiet machine or pass --allow-load", file=sys.stderr)
                        return 1
                    loads.append(load)
                    all_loads.append(load)
                    t, steps = run_once(cases[v])
                    if abs(steps - args.steps) > 1:   # the end time's round-off may add one
                        raise RuntimeError(f"{v}: {steps} steps, expected {args.steps}")
                    cpu[v].append(t)
                    print(f"  {n:5d} cells  {v:14s} repeat {rep + 1}: {t:.2f} s  (load {load:.2f})", flush=True)
            med = {v: statistics.median(cpu[v]) for v in variants}
            results[str(n)] = {
                "steps": args.steps,
                "cpu_s": cpu,
                "median_s": med,
                "ms_per_step": {v: 1e3 * med[v] / args.steps for v in variants},
                "ratio_to_local": {v: med[v] / med["local"] for v in variants},
                "load_1min": [min(loads), max(loads)],
            }
        print()
        print(f"{'cells':>6} {'variant':14s} {'ms/step':>8} {'x local':>8} {'spread':>14}")
        for n, r in results.items():
            for v in variants:
                c = r["cpu_s"][v]
                print(f"{n:>6} {v:14s} {r['ms_per_step'][v]:8.3f} {r['ratio_to_local'][v]:8.2f} "
                      f"{min(c):6.2f}-{max(c):.2f} s")
            print(f"{'':>6} load (1 min) {r['load_1min'][0]:.2f}-{r['load_1min'][1]:.2f}")
        if args.json:
            args.json.parent.mkdir(parents=True, exist_ok=True)
            args.json.write_text(json.dumps({"command": " ".join(sys.argv), "results": results}, indent=1))
    finally:
        shutil.rmtree(work, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
