#!/usr/bin/env python3
"""The largest stable fixed time step of the inclined-column tutorials, by mesh and model.

The column of tutorials/inclinedPlane/pimpleFoam (``local``: granularMuI EKTtable) and of
tutorials/nonLocal/inclinedPlane (``nonlocal``: granularEKT), 25 deg, 2 cm deep, is started from
rest with a fixed ``deltaT`` (no adjustTimeStep, no function objects; the case is built by
``nonlocal_step_cost.make_case``) and run for ``--end`` seconds, for each number of cells and
each step of ``--dt`` (largest first). A run is **stable** when pimpleFoam ends without a
signal or a fatal error, every field is finite, the cell-centred velocity normal to the bed
stays below ``--uy-max`` (m/s) away from the two wall cells (the flux normal to the bed is
zero; the cell-centred normal velocity is what the pressure-velocity coupling leaves, and a
blow-up grows there first) and the surface velocity stays below ``--u-surface-max`` (the
steady surface velocity of both tutorials is 0.98 m/s: a faster layer is not a flow of this
case).
Stability is not monotone in the step (a run at 2e-3 s may survive where 1e-3 s blew up), so
for each mesh the steps are tried from the largest down until ``--stop-after`` in a row are
stable; the **largest stable step** is the largest one below which every step tried was stable,
the smallest unstable one is the smallest that failed. The table gives both per mesh and the
fit ``dt_max ~ dy^k`` through the largest stable steps.

``--set`` edits the case before the run (repeatable): ``KEY=VALUE`` with KEY either a path in
system/fvSolution, system/fvSchemes or system/controlDict (``fvSolution/solvers/p/relTol=0``)
or an entry of constant/transportProperties (``granularEKTCoeffs.conduction=off``).

    . bin/ektfoam-env && python benchmarks/stable_step.py --variants local nonlocal \\
        --cells 64 128 256 [--dt 4e-3 2.83e-3 2e-3 ...] [--end 1] [--set KEY=VALUE ...] \\
        [--json benchmarks/results/stable_step.json]

One solver runs at a time; nothing is timed.
"""
from __future__ import annotations

import argparse
import json
import math
import re
import shutil
import subprocess
import sys
import tempfile
import warnings
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from nonlocal_step_cost import H, make_case

DEFAULT_DT = [8e-3, 5.66e-3, 4e-3, 2.83e-3, 2e-3, 1.41e-3, 1e-3, 7.07e-4, 5e-4, 3.54e-4, 2.5e-4, 1.77e-4, 1.25e-4]


def _value(text: str) -> object:
    for kind in (int, float):
        try:
            return kind(text)
        except ValueError:
            pass
    return text


def apply_settings(case: Path, settings: list[str]) -> None:
    """Edit the case: ``fvSolution/a/b=v`` (system/...), else a transportProperties entry ``a.b=v``."""
    from foamlib import FoamFile

    for item in settings:
        key, sep, raw = item.partition("=")
        if not sep:
            raise SystemExit(f"--set {item!r}: expected KEY=VALUE")
        value = _value(raw)
        head = key.split("/")[0]
        if head in ("fvSolution", "fvSchemes", "controlDict"):
            path, keys = case / "system" / head, tuple(key.split("/")[1:])
        else:
            path, keys = case / "constant" / "transportProperties", tuple(key.split("."))
        f = FoamFile(path)
        with f:
            f[keys] = value


def run_case(variant: str, n: int, dt: float, end: float, settings: list[str], work: Path,
             uy_max: float, u_surface_max: float) -> dict:
    """Build and run one case; return its outcome (stable or not, and why)."""
    import numpy as np
    from foamlib import FoamFieldFile

    steps = max(1, round(end / dt))
    case = work / f"{variant}-{n}-{dt:g}"
    if case.exists():
        shutil.rmtree(case)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        make_case(variant, n, steps, case)
        apply_settings(case, [f"controlDict/deltaT={dt!r}", f"controlDict/endTime={steps * dt!r}",
                              f"controlDict/writeInterval={steps}", *settings])
    with open(case / "log.pimpleFoam", "w") as log:
        rc = subprocess.run(["pimpleFoam"], cwd=case, stdout=log, stderr=subprocess.STDOUT, check=False).returncode
    text = (case / "log.pimpleFoam").read_text(errors="replace")
    times = re.findall(r"^Time = (\S+)", text, flags=re.MULTILINE)
    out: dict = {"variant": variant, "cells": n, "dt": dt, "rc": rc,
                 "last_time": float(times[-1]) if times else 0.0}
    if "sigFpe::sigHandler" in text or rc < 0:
        out.update(stable=False, reason=f"signal (rc {rc})")
    elif rc != 0 or "FOAM FATAL" in text:
        line = next((ln for ln in text.splitlines() if ln.strip() and "FATAL" not in ln
                     and text.find(ln) > text.find("FOAM FATAL")), "")
        out.update(stable=False, reason=f"fatal error: {line.strip()[:100]}")
    else:
        last = max((p for p in case.iterdir() if p.is_dir() and re.fullmatch(r"[0-9.e+-]+", p.name)),
                   key=lambda p: float(p.name))
        U = np.asarray(FoamFieldFile(last / "U").internal_field, float).reshape(-1, 3)
        finite = all(np.isfinite(np.asarray(FoamFieldFile(last / f).internal_field, float)).all()
                     for f in ("U", "p", "nu"))
        uy = float(np.abs(U[2:-2, 1]).max())
        out.update(u_surface=float(U[-1, 0]), u_mean=float(U[:, 0].mean()), uy_interior=uy)
        if not finite:
            out.update(stable=False, reason="NaN/Inf in the fields")
        elif uy > uy_max:
            out.update(stable=False, reason=f"|Uy| {uy:.2g} m/s > {uy_max:g} away from the walls")
        elif U[-1, 0] > u_surface_max:
            out.update(stable=False, reason=f"surface velocity {U[-1, 0]:.3g} m/s > {u_surface_max:g}")
        else:
            out.update(stable=True, reason="")
    shutil.rmtree(case, ignore_errors=True)
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--variants", nargs="+", default=["local", "nonlocal"], choices=["local", "nonlocal", "EKTtable"])
    ap.add_argument("--cells", type=int, nargs="+", default=[64, 128, 256])
    ap.add_argument("--dt", type=float, nargs="+", default=DEFAULT_DT, help="steps to try [s], largest first")
    ap.add_argument("--end", type=float, default=1.0, help="simulated time from rest [s] (default 1)")
    ap.add_argument("--uy-max", type=float, default=1e-2, help="largest |Uy| away from the walls [m/s]")
    ap.add_argument("--u-surface-max", type=float, default=1.1,
                    help="largest surface velocity [m/s]: both tutorials end at 0.98 m/s (steady), faster is not "
                         "a flow of this case (default 1.1)")
    ap.add_argument("--set", dest="settings", action="append", default=[], metavar="KEY=VALUE")
    ap.add_argument("--stop-after", type=int, default=3, help="stop a mesh after this many stable steps in a row")
    ap.add_argument("--json", type=Path)
    args = ap.parse_args(argv)
    dts = sorted(args.dt, reverse=True)
    work = Path(tempfile.mkdtemp(prefix="ektfoam-stable-step-"))
    rows: list[dict] = []
    summary: dict = {}
    try:
        for v in args.variants:
            for n in args.cells:
                seen_unstable = None
                largest = None
                n_stable = 0
                for dt in dts:
                    r = run_case(v, n, dt, args.end, args.settings, work, args.uy_max, args.u_surface_max)
                    rows.append(r)
                    tag = "stable" if r["stable"] else f"UNSTABLE at t = {r['last_time']:g} s: {r['reason']}"
                    extra = f"  u(h) {r['u_surface']:.4f} m/s" if "u_surface" in r else ""
                    print(f"  {v:8s} {n:4d} cells  dt {dt:8.3g} s  dt/dy2 {dt / (H / n) ** 2:9.3g} s/m2  {tag}{extra}",
                          flush=True)
                    if r["stable"]:
                        n_stable += 1
                        if largest is None:
                            largest = dt
                        if n_stable >= args.stop_after:
                            break
                    else:
                        # stability is not monotone in dt: the largest stable step is the largest
                        # one below which every step tried is stable
                        seen_unstable = dt
                        largest = None
                        n_stable = 0
                summary[f"{v}/{n}"] = {"largest_stable": largest, "smallest_unstable": seen_unstable}
        print()
        print(f"{'variant':8s} {'cells':>5s} {'dy [m]':>9s} {'largest stable dt':>18s} {'smallest unstable':>18s}")
        for v in args.variants:
            pts = []
            for n in args.cells:
                s = summary[f"{v}/{n}"]
                ls, su = s["largest_stable"], s["smallest_unstable"]
                print(f"{v:8s} {n:5d} {H / n:9.3g} {ls if ls else '-':>18} {su if su else '-':>18}")
                if ls and su:
                    pts.append((math.log(H / n), math.log(ls)))
            if len(pts) >= 2:
                xs, ys = zip(*pts)
                mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
                k = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)
                summary[f"{v}/exponent"] = k
                print(f"{v:8s} fit dt_max ~ dy^{k:.2f} (bracketed meshes only)")
        if args.json:
            args.json.parent.mkdir(parents=True, exist_ok=True)
            args.json.write_text(json.dumps({"command": " ".join(sys.argv), "end": args.end,
                                             "settings": args.settings, "runs": rows, "summary": summary},
                                            indent=1))
    finally:
        shutil.rmtree(work, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
