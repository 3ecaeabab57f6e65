#!/usr/bin/env python3
"""Parallel scaling of a 3D granularMuI case: 1 versus 2 MPI processes, measured honestly.

The case: a granular lid-driven cube (n x n x n cells, 0.1 m side, lid at 0.1 m/s, noSlip
walls, pimpleFoam + granularMuI with the EKTtable law and a cap, confining kinematic pressure
level 1 m2/s2, GAMG for the pressure), run for a fixed number of time steps

- serially and decomposed on 2 processes (``decomposePar`` with ``simple``, ``mpirun -np 2
  -parallel``, ``reconstructPar``): strong scaling, medians of ``--repeats`` solver wall times;
- two serial copies at the same time ("pair"): if each runs slower than alone, the two cores
  share something (memory bandwidth, cache) and no decomposition can beat that ratio;
- weak scaling: 1 process at n^3 cells against 2 processes at 2 n^3 cells (the cube doubled in z);
- memory: the largest resident set of the solver processes (summed over ranks), per cell;
- the pressure solver's iterations per solve, serial against decomposed (a processor-local
  smoother and coarsest level change them), and the serial = parallel difference of the fields.

Before the first run the 1-minute load average must be at most ``--max-load`` (0.3 by default),
and before every run the CPUs must be idle (at most 5 % busy over 3 s, from /proc/stat: the
load average lags a minute behind the benchmark's own runs); otherwise the script waits up to
``--wait`` seconds and then refuses to report. Writes ``docs/scaling.md``, ``docs/figures/scaling.png`` and a JSON of every number.

    . bin/ektfoam-env && python benchmarks/strong_scaling.py [--sizes 60 100] [--steps 10]
        [--repeats 3] [--output docs]
"""
from __future__ import annotations

import argparse
import json
import os
import platform
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
TEMPLATE = ROOT / "tests" / "openfoam" / "cases" / "cavity"
DT = 1e-5


class LoadTooHigh(RuntimeError):
    pass


def cpu_busy(seconds: float = 3.0) -> float:
    """Fraction of all cores busy over the next ``seconds`` (from /proc/stat)."""

    def read() -> tuple[int, int]:
        f = [int(x) for x in Path("/proc/stat").read_text().split("\n", 1)[0].split()[1:]]
        return sum(f), f[3] + f[4]          # total, idle + iowait

    t0, i0 = read()
    time.sleep(seconds)
    t1, i1 = read()
    return 1.0 - (i1 - i0) / max(t1 - t0, 1)


FIRST = [True]


def wait_quiet(max_load: float, wait: float, max_busy: float = 0.05) -> float:
    """Wait for a quiet machine; return the 1-min load at the start of the run.

    The first run needs the 1-min load average <= ``max_load``. The load average lags by about a
    minute, so after the benchmark's own runs it stays high on an idle machine: later runs need
    the CPUs idle (busy <= ``max_busy`` of all cores over 3 s) instead, which is what "nothing
    else is running" means; both figures are recorded.
    """
    t0 = time.time()
    while True:
        load = os.getloadavg()[0]
        busy = cpu_busy()
        ok = busy <= max_busy and (load <= max_load or not FIRST[0])
        if ok:
            FIRST[0] = False
            BUSY.append(busy)
            return load
        if time.time() - t0 > wait:
            raise LoadTooHigh(f"1-min load {load:.2f} (limit {max_load}), CPUs {100 * busy:.0f} % busy "
                              f"(limit {100 * max_busy:.0f} %) after waiting {wait:.0f} s")
        time.sleep(2)


BUSY: list[float] = []


def make_case(dst: Path, n: int, steps: int, nz: int | None = None) -> Path:
    from foamlib import FoamFile

    from ektfoam.cases.clone import set_entries

    nz = nz or n
    shutil.copytree(TEMPLATE, dst)
    side = 0.1
    (dst / "system" / "blockMeshDict").write_text(f"""FoamFile {{ version 2.0; format ascii; class dictionary; object blockMeshDict; }}
scale 1;
vertices ((0 0 0) ({side} 0 0) ({side} {side} 0) (0 {side} 0)
          (0 0 {side * nz / n}) ({side} 0 {side * nz / n}) ({side} {side} {side * nz / n}) (0 {side} {side * nz / n}));
blocks (hex (0 1 2 3 4 5 6 7) ({n} {n} {nz}) simpleGrading (1 1 1));
boundary
(
    lid {{ type wall; faces ((3 7 6 2)); }}
    walls {{ type wall; faces ((0 4 7 3) (2 6 5 1) (1 5 4 0) (0 3 2 1) (4 5 6 7)); }}
);
""")
    for name in ("U", "p"):
        f = FoamFile(dst / "0.orig" / name)
        with f:
            del f["boundaryField"]["frontAndBack"]
    set_entries(dst / "system" / "controlDict", {
        "deltaT": DT, "endTime": steps * DT, "writeControl": "timeStep", "writeInterval": steps,
        "writeFormat": "binary"})
    tp = FoamFile(dst / "constant" / "transportProperties")
    with tp:
        tp["granularMuICoeffs", "law"] = "EKTtable"
        tp["granularMuICoeffs", "writeFields"] = []
    fv = FoamFile(dst / "system" / "fvSolution")
    with fv:
        fv["solvers", "p"] = {"solver": "GAMG", "smoother": "GaussSeidel", "tolerance": 1e-8, "relTol": 0.01}
        fv["solvers", "pFinal"] = {"solver": "GAMG", "smoother": "GaussSeidel", "tolerance": 1e-8, "relTol": 0}
        fv["solvers", '"(U|UFinal)"', "tolerance"] = 1e-10
    (dst / "system" / "decomposeParDict").write_text(
        "FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }\n"
        "numberOfSubdomains 2;\nmethod simple;\ncoeffs { n (1 1 2); }\n")
    shutil.copytree(dst / "0.orig", dst / "0")
    _run(["blockMesh"], dst)
    return dst


class RssSampler:
    """The largest sum of VmRSS over processes named ``name`` (all ranks), sampled every 0.2 s."""

    def __init__(self, name: str = "pimpleFoam"):
        self.name, self.peak, self._stop = name, 0, threading.Event()
        self._thread = threading.Thread(target=self._loop, daemon=True)

    def _loop(self) -> None:
        while not self._stop.is_set():
            total = 0
            for d in Path("/proc").iterdir():
                if not d.name.isdigit():
                    continue
                try:
                    status = (d / "status").read_text()
                except OSError:
                    continue
                if re.search(rf"^Name:\s+{self.name}$", status, flags=re.M):
                    m = re.search(r"^VmRSS:\s+(\d+) kB", status, flags=re.M)
                    total += int(m.group(1)) if m else 0
            self.peak = max(self.peak, total)
            self._stop.wait(0.2)

    def __enter__(self) -> RssSampler:
        self._thread.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self._stop.set()
        self._thread.join()


def _run(cmd: list[str], case: Path, log: str | None = None) -> float:
    name = log or f"log.{cmd[3] if cmd[0] == 'mpirun' else cmd[0]}"
    t0 = time.perf_counter()
    with open(case / name, "w") as out:
        proc = subprocess.run(cmd + ["-case", str(case)], stdout=out, stderr=subprocess.STDOUT)
    if proc.returncode != 0:
        sys.exit(f"strong_scaling: {' '.join(cmd)} failed in {case} (see {case / name})")
    return time.perf_counter() - t0


def solve(case: Path, nproc: int) -> tuple[float, float]:
    """Run the solver (serial or decomposed); (wall seconds, peak RSS in MB summed over ranks)."""
    for t in case.iterdir():
        if t.is_dir() and re.fullmatch(r"[0-9.e+-]+", t.name) and t.name != "0":
            shutil.rmtree(t)
    with RssSampler() as rss:
        if nproc == 1:
            wall = _run(["pimpleFoam"], case)
        else:
            wall = _run(["mpirun", "-np", str(nproc), "pimpleFoam", "-parallel"], case)
    return wall, rss.peak / 1024


def loop_time(log: Path) -> float:
    """CPU seconds of rank 0 from the end of the first step to the end of the last (start-up,
    mesh reading and the first step excluded; with MPI's busy waiting CPU time ~ wall time)."""
    t = [float(x) for x in re.findall(r"^ExecutionTime = ([0-9.eE+-]+) s", log.read_text(), flags=re.M)]
    return t[-1] - t[0] if len(t) > 1 else float("nan")


def p_iterations(log: Path) -> float:
    its = [int(m) for m in re.findall(r"Solving for p, .*No Iterations (\d+)", log.read_text())]
    return float(np.mean(its)) if its else float("nan")


def fields(case: Path, time_name: str) -> dict[str, np.ndarray]:
    from ektfoam.cases.read import scalar_field, vector_field

    return {"U": vector_field(case, time_name, "U"), "p": scalar_field(case, time_name, "p"),
            "nu": scalar_field(case, time_name, "nu")}


def measure_size(n: int, steps: int, repeats: int, work: Path, quiet) -> dict:
    serial = make_case(work / f"s{n}", n, steps)
    par = make_case(work / f"p{n}", n, steps)
    _run(["decomposePar", "-force"], par)
    pair = [make_case(work / f"pair{n}-{k}", n, steps) for k in (0, 1)]
    res: dict = {"cells": n ** 3, "serial": [], "parallel": [], "pair": [], "loads": [],
                 "loop_serial": [], "loop_parallel": []}
    for k in range(repeats):
        res["loads"].append(quiet())
        t, m1 = solve(serial, 1)
        res["serial"].append(t)
        res["loop_serial"].append(loop_time(serial / "log.pimpleFoam"))
        res["loads"].append(quiet())
        t, m2 = solve(par, 2)
        res["parallel"].append(t)
        res["loop_parallel"].append(loop_time(par / "log.pimpleFoam"))
        print(f"  {n ** 3:9d} cells, repeat {k + 1}: 1 process {res['serial'][-1]:.2f} s, "
              f"2 processes {res['parallel'][-1]:.2f} s (load {res['loads'][-2]:.2f}, {res['loads'][-1]:.2f})",
              flush=True)
    res["mem_MB"] = {"1": m1, "2": m2}
    # two serial copies at once: the cores' shared resources
    res["loads"].append(quiet())
    out: list[float] = [0.0, 0.0]

    def one(k: int) -> None:
        out[k] = solve(pair[k], 1)[0]

    th = [threading.Thread(target=one, args=(k,)) for k in (0, 1)]
    for t_ in th:
        t_.start()
    for t_ in th:
        t_.join()
    res["pair"] = out
    print(f"  {n ** 3:9d} cells, two serial runs at once: {out[0]:.2f} s, {out[1]:.2f} s", flush=True)
    res["p_iterations"] = {"1": p_iterations(serial / "log.pimpleFoam"), "2": p_iterations(par / "log.pimpleFoam")}
    _run(["reconstructPar", "-latestTime"], par)
    t_end = f"{steps * DT:g}"
    a, b = fields(serial, t_end), fields(par, t_end)
    res["serial_vs_parallel"] = {k: float(np.max(np.abs(a[k] - b[k])) / np.max(np.abs(a[k]))) for k in a}
    res["steps"] = steps
    return res


def weak(n: int, steps: int, repeats: int, work: Path, quiet) -> dict:
    one = make_case(work / f"w1-{n}", n, steps)
    two = make_case(work / f"w2-{n}", n, steps, nz=2 * n)
    _run(["decomposePar", "-force"], two)
    t1, t2, loads = [], [], []
    for _ in range(repeats):
        loads.append(quiet())
        t1.append(solve(one, 1)[0])
        loads.append(quiet())
        t2.append(solve(two, 2)[0])
    print(f"  weak: {n ** 3} cells on 1 process {statistics.median(t1):.2f} s, "
          f"{2 * n ** 3} cells on 2 {statistics.median(t2):.2f} s", flush=True)
    return {"cells_per_process": n ** 3, "one": t1, "two": t2, "loads": loads,
            "p_iterations": {"1": p_iterations(one / "log.pimpleFoam"), "2": p_iterations(two / "log.pimpleFoam")}}


def report(results: dict, args: argparse.Namespace) -> str:
    cpu = next((ln.split(":", 1)[1].strip() for ln in Path("/proc/cpuinfo").read_text().splitlines()
                if ln.startswith("model name")), "unknown CPU")
    lines = [
        "# Parallel scaling: 1 versus 2 processes", "",
        f"Granular lid-driven cube (3D), pimpleFoam + granularMuI (EKTtable, cap), GAMG pressure, "
        f"{args.steps} time steps; solver wall time including start-up, median of {args.repeats} "
        f"('time loop': rank 0's CPU time from the end of step 1 to the last step, start-up excluded). "
        f"Machine: {cpu}, {os.cpu_count()} cores, {platform.node()}; "
        f"{time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}. The first run started with the 1-minute "
        f"load average at or below {args.max_load}, every run with the CPUs idle (below).",
        f"Command: `python benchmarks/strong_scaling.py --sizes {' '.join(map(str, args.sizes))} "
        f"--steps {args.steps} --repeats {args.repeats} --weak {args.weak}`. 'Two serial at once': two "
        "independent serial copies started together; their slow-down against one alone is what the two "
        "cores lose by sharing memory bandwidth and cache, a bound no decomposition can beat. Serial vs "
        "parallel: max |difference|/max |field| after the run (GAMG to 1e-8 with relTol 0.01: the "
        "difference is the linear solvers' tolerance, the processor-local smoothing changes the iterates).", "",
        "| cells | 1 process [s] | 2 processes [s] | speed-up | time loop speed-up | two serial at once [s] | "
        "pair slow-down | p iterations 1 / 2 | memory [B/cell] 1 / 2 | serial vs parallel (U, p, nu) |",
        "|---|---|---|---|---|---|---|---|---|---|"]
    for r in results["strong"]:
        t1, t2 = statistics.median(r["serial"]), statistics.median(r["parallel"])
        pair = statistics.mean(r["pair"])
        mem = {k: v * 2**20 / r["cells"] for k, v in r["mem_MB"].items()}
        d = r["serial_vs_parallel"]
        lines.append(
            f"| {r['cells']:,} | {t1:.2f} ({', '.join(f'{x:.2f}' for x in r['serial'])}) | "
            f"{t2:.2f} ({', '.join(f'{x:.2f}' for x in r['parallel'])}) | **{t1 / t2:.2f}** | "
            f"{statistics.median(r['loop_serial']) / statistics.median(r['loop_parallel']):.2f} | "
            f"{', '.join(f'{x:.2f}' for x in r['pair'])} | {pair / t1:.2f} | "
            f"{r['p_iterations']['1']:.1f} / {r['p_iterations']['2']:.1f} | {mem['1']:.0f} / {mem['2']:.0f} | "
            f"{d['U']:.1e}, {d['p']:.1e}, {d['nu']:.1e} |")
    w = results.get("weak")
    if w:
        t1, t2 = statistics.median(w["one"]), statistics.median(w["two"])
        lines += ["", f"Weak scaling: {w['cells_per_process']:,} cells per process: 1 process {t1:.2f} s, "
                  f"2 processes (twice the cells) {t2:.2f} s: efficiency t1/t2 = **{t1 / t2:.2f}** "
                  f"(p iterations {w['p_iterations']['1']:.1f} / {w['p_iterations']['2']:.1f})."]
    loads = [x for r in results["strong"] for x in r["loads"]] + (w["loads"] if w else [])
    lines += ["", f"1-minute load before the runs: {min(loads):.2f} to {max(loads):.2f} (the first run at "
              f"{loads[0]:.2f}; later figures include the benchmark's own previous runs); CPUs busy in the 3 s "
              f"before each run: {100 * min(BUSY):.1f} to {100 * max(BUSY):.1f} %.", "",
              "![scaling](figures/scaling.png)", ""]
    return "\n".join(lines)


def figure(results: dict, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(5.5, 3.8))
    cells = [r["cells"] for r in results["strong"]]
    sp = [statistics.median(r["serial"]) / statistics.median(r["parallel"]) for r in results["strong"]]
    pair = [statistics.median(r["serial"]) / statistics.mean(r["pair"]) * 2 for r in results["strong"]]
    loop = [statistics.median(r["loop_serial"]) / statistics.median(r["loop_parallel"]) for r in results["strong"]]
    ax.plot(cells, sp, "o-", label="speed-up on 2 processes, whole run")
    ax.plot(cells, loop, "^-", label="speed-up on 2 processes, time loop only")
    ax.plot(cells, pair, "s--", label="two serial runs at once: throughput / one run (bandwidth bound)")
    ax.axhline(2, color="0.6", lw=0.8)
    ax.axhline(1.7, color="0.6", lw=0.8, ls=":")
    ax.text(cells[0], 1.72, "target 1.7", fontsize=7, color="0.4")
    ax.text(cells[0], 2.02, "ideal 2", fontsize=7, color="0.4")
    ax.set(xscale="log", xlabel="cells", ylabel="ratio", ylim=(0, 2.2), title="1 -> 2 processes")
    ax.legend(fontsize=7, loc="lower right")
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=120)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sizes", type=int, nargs="+", default=[60, 100],
                    help="cells per side of the cube (default 60 100: 216,000 and 1,000,000 cells)")
    ap.add_argument("--steps", type=int, default=10, help="time steps per run (default 10)")
    ap.add_argument("--repeats", type=int, default=3, help="runs of each, median wall time (default 3)")
    ap.add_argument("--weak", type=int, default=60, help="cells per side per process of the weak test (0: none)")
    ap.add_argument("--max-load", type=float, default=0.3)
    ap.add_argument("--wait", type=float, default=300, help="seconds to wait for a quiet machine before refusing")
    ap.add_argument("--output", type=Path, default=ROOT / "docs")
    args = ap.parse_args(argv)
    work = Path(tempfile.mkdtemp(prefix="ektfoam-scaling-"))

    def quiet() -> float:
        return wait_quiet(args.max_load, args.wait)

    try:
        results = {"strong": [measure_size(n, args.steps, args.repeats, work, quiet) for n in args.sizes]}
        if args.weak:
            results["weak"] = weak(args.weak, args.steps, args.repeats, work, quiet)
    except LoadTooHigh as e:
        print(f"strong_scaling: refused: {e}; nothing reported (run on a quiet machine)", file=sys.stderr)
        return 1
    finally:
        shutil.rmtree(work, ignore_errors=True)
    md = report(results, args)
    args.output.mkdir(parents=True, exist_ok=True)
    (args.output / "scaling.md").write_text(md)
    (args.output / "scaling.json").write_text(json.dumps(results, indent=1))
    figure(results, args.output / "figures" / "scaling.png")
    print(md)
    return 0


if __name__ == "__main__":
    sys.exit(main())
