#!/usr/bin/env python3
"""The largest stable fixed time step of a transient sidewall chute, by viscosity cap nuMax.

tutorials/sidewallChute (W = H = 20 mm, glass beads, JopForterrePouliquen, ``cap``) is prepared
by its own Allrun (mesh, derived files, ``0``; the solver and the validation cut off) and turned
into a transient case: buoyantBoussinesqPimpleFoam (gravity normal to the base in p_rgh, the
along-slope gravity as the fvOptions body force, as in the steady tutorial), ``Euler``, no
under-relaxation, no function objects, from rest, a fixed ``deltaT`` (no adjustTimeStep) to
``--end`` seconds. For each ``nuMax`` and each number of pressure correctors the step is halved
from ``--dt-max`` until ``--confirm`` steps in a row are stable and max ``U_x`` at the end
changes by less than ``--accuracy`` between two halvings. Stability is not monotone in the
step: the **largest stable step** is the largest one below which every step tried was stable,
the smallest unstable one the smallest that failed (larger steps that passed are listed as
``stable_above_an_unstable_step``). The **accurate step** is the largest whose max ``U_x`` is
within ``--accuracy`` of the finest run's. ``--coeff KEY=VALUE`` adds a granularMuICoeffs entry
(``lowIRegularisation=BarkerGray``: the well-posed low-I branch).

A run is **stable** when the solver ends at ``--end`` without a signal or a fatal error, the
fields are finite, the secondary velocity (``U_y``, ``U_z``: zero in the exact solution, a
unidirectional flow along the cyclic x) stays below ``--secondary-max`` times max ``|U_x|``, the
along-slope velocity is mirror-symmetric about mid-gap to ``--asymmetry-max`` (as the exact
solution), and max ``U_x`` stays below ``g sin(theta) t_end`` (times 1.01): the free fall of the
body force, which any friction only slows, so anything faster is not a flow of this case.

    . bin/ektfoam-env && python benchmarks/chute_time_step.py [--cells 16] [--end 0.1] \\
        [--numax 1 0.1 0.01] [--correctors 4 2] [--dt-max 1.25e-2] [--confirm 2] \\
        [--json benchmarks/results/chute_time_step.json]

One solver runs at a time. The execution times it records are those of a shared machine
(the load average is recorded with them): indications, not benchmarks.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
TUTORIAL = ROOT / "tutorials" / "sidewallChute"
SOLVER = "buoyantBoussinesqPimpleFoam"

CONTROL = """FoamFile {{ version 2.0; format ascii; class dictionary; object controlDict; }}
libs            ("libektRheology.so");
application     {solver};
startFrom       startTime;
startTime       0;
stopAt          endTime;
endTime         {end!r};
deltaT          {dt!r};
adjustTimeStep  no;
writeControl    timeStep;
writeInterval   {steps};
purgeWrite      0;
writeFormat     ascii;
writePrecision  12;
writeCompression off;
timeFormat      general;
timePrecision   12;
runTimeModifiable false;
"""

SOLUTION = """FoamFile {{ version 2.0; format ascii; class dictionary; object fvSolution; }}
solvers
{{
    p_rgh
    {{
        solver          GAMG;
        smoother        DIC;
        tolerance       {ptol!r};
        relTol          0.01;
    }}
    p_rghFinal
    {{
        $p_rgh;
        relTol          0;
    }}
    "(U|UFinal)"
    {{
        solver          PBiCGStab;
        preconditioner  DILU;
        tolerance       {utol!r};
        relTol          0;
    }}
    "(T|TFinal)"
    {{
        solver          PBiCGStab;
        preconditioner  DILU;
        tolerance       1;
        relTol          0;
    }}
}}
#include "$FOAM_CASE/constant/slope"
PIMPLE
{{
    momentumPredictor   yes;
    nOuterCorrectors    {outer};
    nCorrectors         {correctors};
    nNonOrthogonalCorrectors 0;
    pRefPoint           $pRefPoint;
    pRefValue           $pRefValue;
}}
"""


def prepare(ny: int, work: Path) -> Path:
    """The tutorial at ``ny`` cells across the gap, prepared by its Allrun up to the solver."""
    base = work / f"base-{ny}"
    shutil.copytree(TUTORIAL, base, ignore=shutil.ignore_patterns("log.*", "processor*", "validation"))
    allrun = (base / "Allrun").read_text()
    cut = allrun.index("if $parallel")
    (base / "Allrun").write_text(allrun[:cut] + "exit 0\n")
    proc = subprocess.run(["./Allrun", "-mesh", str(ny)], cwd=base, capture_output=True, text=True)
    if proc.returncode != 0:
        raise SystemExit(f"Allrun (preparation) failed:\n{proc.stdout[-2000:]}\n{proc.stderr[-2000:]}")
    schemes = base / "system" / "fvSchemes"
    text = schemes.read_text()
    text, n = re.subn(r"(ddtSchemes\s*\{\s*default\s+)steadyState;", r"\1Euler;", text)
    if n != 1:
        raise SystemExit(f"{schemes}: no 'ddtSchemes {{ default steadyState; }}' to replace")
    schemes.write_text(text)
    return base


def meta(base: Path) -> dict:
    size = dict(re.findall(r"^(\w+)\s+(\S+);", (base / "constant" / "meshSize").read_text(), re.M))
    slope = dict(re.findall(r"^(\w+)\s+(\S+);", (base / "constant" / "slope").read_text(), re.M))
    ny, W = int(size["ny"]), float(size["W"])
    return {
        "ny": ny,
        "nz": int(size["nz"]),
        "W": W,
        "H": float(size["H"]),
        "dx": W / ny,
        "theta": float(slope["theta"]),
        "g": float(slope["g"]),
    }


def run_one(
    base: Path,
    work: Path,
    numax: float,
    dt: float,
    end: float,
    outer: int,
    correctors: int,
    ptol: float,
    utol: float,
    secondary_max: float,
    asymmetry_max: float,
    timeout: float,
    logs: Path | None,
    coeffs: list[str] = (),
) -> dict:
    import numpy as np

    from ektfoam.cases.read import vector_field

    m = meta(base)
    steps = max(1, round(end / dt))
    case = work / f"nu{numax:g}-c{correctors}-dt{dt:.4g}"
    if case.exists():
        shutil.rmtree(case)
    shutil.copytree(base, case)
    tp = case / "constant" / "transportProperties"
    text, n = re.subn(r"(\n\s*nuMax\s+)[^;]+;", rf"\g<1>{numax!r};", tp.read_text())
    if n != 1:
        raise SystemExit(f"{tp}: no nuMax entry")
    for item in coeffs:  # extra granularMuICoeffs entries, KEY=VALUE
        key, _, value = item.partition("=")
        text, n = re.subn(r"(granularMuICoeffs\s*\{)", rf"\g<1>\n    {key} {value};", text)
        if n != 1:
            raise SystemExit(f"{tp}: no granularMuICoeffs dictionary")
    tp.write_text(text)
    (case / "system" / "controlDict").write_text(CONTROL.format(solver=SOLVER, end=steps * dt, dt=dt, steps=steps))
    (case / "system" / "fvSolution").write_text(
        SOLUTION.format(ptol=ptol, utol=utol, outer=outer, correctors=correctors)
    )
    load0 = os.getloadavg()[0]
    t0 = time.time()
    with open(case / f"log.{SOLVER}", "w") as log:
        proc = subprocess.Popen([SOLVER], cwd=case, stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
        try:
            rc = proc.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()
            rc = None
    wall = time.time() - t0
    text = (case / f"log.{SOLVER}").read_text(errors="replace")
    if logs is not None:
        logs.mkdir(parents=True, exist_ok=True)
        shutil.copy(case / f"log.{SOLVER}", logs / f"{case.name}.log")
    times = re.findall(r"^Time = (\S+)", text, flags=re.M)
    exec_times = re.findall(r"^ExecutionTime = (\S+) s", text, flags=re.M)
    cos = [float(x) for x in re.findall(r"^Courant Number mean: \S+ max: (\S+)", text, flags=re.M)]
    out: dict = {
        "nuMax": numax,
        "dt": dt,
        "steps": steps,
        "nCorrectors": correctors,
        "nOuterCorrectors": outer,
        "rc": rc,
        "last_time": float(times[-1]) if times else 0.0,
        "execution_time_s": float(exec_times[-1]) if exec_times else None,
        "wall_s": round(wall, 1),
        "load_avg_1min": [round(load0, 2), round(os.getloadavg()[0], 2)],
        "max_courant": max(cos) if cos else None,
    }
    u_free = m["g"] * math.sin(math.radians(m["theta"])) * steps * dt
    if rc is None:
        out.update(stable=None, reason=f"timeout after {timeout:g} s at t = {out['last_time']:g} s")
    elif "sigFpe" in text or rc < 0:
        out.update(stable=False, reason=f"signal (rc {rc}) at t = {out['last_time']:g} s")
    elif rc != 0 or "FOAM FATAL" in text:
        after = text[text.find("FOAM FATAL") :].splitlines()[1:]
        line = next((ln.strip() for ln in after if ln.strip()), "")
        out.update(stable=False, reason=f"fatal error at t = {out['last_time']:g} s: {line[:100]}")
    else:
        last = max(
            (p for p in case.iterdir() if p.is_dir() and re.fullmatch(r"[0-9.e+-]+", p.name)),
            key=lambda p: float(p.name),
        )
        try:
            U = vector_field(case, last.name, "U")
            finite = bool(np.isfinite(U).all())
        except Exception as exc:  # an unreadable (nan) field
            U, finite = None, False
            out["read_error"] = str(exc)[:200]
        if not finite or U is None:
            out.update(stable=False, reason="NaN/Inf in U")
        else:
            ux = float(np.abs(U[0]).max())
            sec = float(np.abs(U[1:]).max())
            # mirror symmetry about mid-gap: cells are ordered x fastest, then y, then z
            u3 = U[0].reshape(m["nz"], m["ny"])
            asym = float(np.abs(u3 - u3[:, ::-1]).max() / max(ux, 1e-300))
            out.update(
                last_time=float(last.name),
                ux_max=ux,
                secondary_ratio=sec / max(ux, 1e-300),
                asymmetry=asym,
                u_free_fall=u_free,
            )
            if sec > secondary_max * ux:
                out.update(stable=False, reason=f"|U_y|,|U_z| {sec:.3g} m/s > {secondary_max:g} max|U_x|")
            elif asym > asymmetry_max:
                out.update(stable=False, reason=f"asymmetry {asym:.2g} > {asymmetry_max:g}")
            elif ux > 1.01 * u_free:
                out.update(stable=False, reason=f"max U_x {ux:.3g} m/s > free fall {u_free:.3g} m/s")
            else:
                out.update(stable=True, reason="")
    shutil.rmtree(case, ignore_errors=True)
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(
        description=__doc__.split("\n\n")[0], formatter_class=argparse.ArgumentDefaultsHelpFormatter
    )
    ap.add_argument(
        "--cells", type=int, nargs="+", default=[16], help="cells across the gap (cubic cells, nz = cells H/W)"
    )
    ap.add_argument("--numax", type=float, nargs="+", default=[1.0, 0.1, 0.01], help="viscosity caps [m2/s]")
    ap.add_argument("--correctors", type=int, nargs="+", default=[4, 2], help="PIMPLE nCorrectors to try")
    ap.add_argument("--outer", type=int, default=1, help="PIMPLE nOuterCorrectors")
    ap.add_argument("--end", type=float, default=0.1, help="simulated time from rest [s]")
    ap.add_argument("--dt-max", type=float, default=1.25e-2, help="first (largest) step [s]; then halved")
    ap.add_argument("--dt-min", type=float, default=1e-7, help="give up below this step [s]")
    ap.add_argument("--confirm", type=int, default=2, help="stop after this many stable steps in a row")
    ap.add_argument(
        "--accuracy",
        type=float,
        default=0.01,
        help="keep halving until max U_x at the end changes by less than this fraction between two "
        "halvings (0: stop at --confirm stable steps); the accurate step is the largest within it "
        "of the finest run",
    )
    ap.add_argument("--max-steps", type=int, default=40000, help="skip a run with more steps")
    ap.add_argument(
        "--secondary-max", type=float, default=1e-3, help="largest max(|U_y|,|U_z|) / max|U_x| of a stable run"
    )
    ap.add_argument(
        "--asymmetry-max",
        type=float,
        default=1e-3,
        help="largest max|U_x(y) - U_x(W - y)| / max|U_x| of a stable run (the exact flow is symmetric)",
    )
    ap.add_argument("--p-tol", type=float, default=1e-10, help="p_rgh/p_rghFinal tolerance")
    ap.add_argument("--u-tol", type=float, default=1e-12, help="U/UFinal tolerance (relTol 0)")
    ap.add_argument("--timeout", type=float, default=900, help="per run [s]: a longer run is killed")
    ap.add_argument(
        "--coeff",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="an extra granularMuICoeffs entry (repeatable), e.g. lowIRegularisation=BarkerGray",
    )
    ap.add_argument("--logs", type=Path, help="copy every solver log here")
    ap.add_argument("--json", type=Path, help="write the runs and the table here")
    args = ap.parse_args(argv)

    work = Path(tempfile.mkdtemp(prefix="wt3d-chute-dt-", dir="/tmp"))
    rows: list[dict] = []
    table: list[dict] = []
    cases: dict = {}
    try:
        for ny in args.cells:
            base = prepare(ny, work)
            m = meta(base)
            cases[ny] = m
            dx = m["dx"]
            print(
                f"sidewallChute {m['ny']} x {m['nz']} cells, dx = {dx:.4g} m, {SOLVER}, end {args.end:g} s, "
                f"nOuterCorrectors {args.outer}",
                flush=True,
            )
            for nc in args.correctors:
                accuracy = args.accuracy or None
                for nu in args.numax:
                    unstable = None
                    stable_above: list[float] = []  # stable steps above an unstable one (not monotone)
                    chain: list[dict] = []  # the stable runs since the last unstable one
                    converged = False
                    dt = args.dt_max
                    while dt >= args.dt_min:
                        steps = round(args.end / dt)
                        if steps > args.max_steps:
                            print(
                                f"  nuMax {nu:<5g} nCorr {nc}  dt {dt:9.3g} s  skipped: {steps} steps > "
                                f"--max-steps {args.max_steps}",
                                flush=True,
                            )
                            break
                        r = run_one(
                            base,
                            work,
                            nu,
                            dt,
                            args.end,
                            args.outer,
                            nc,
                            args.p_tol,
                            args.u_tol,
                            args.secondary_max,
                            args.asymmetry_max,
                            args.timeout,
                            args.logs,
                            args.coeff,
                        )
                        r["cells"] = ny
                        rows.append(r)
                        tag = {True: "stable", False: "UNSTABLE", None: "TIMEOUT"}[r["stable"]]
                        extra = (
                            (
                                f"  max Ux {r['ux_max']:.4g} m/s  sec/Ux {r['secondary_ratio']:.2g}  "
                                f"asym {r['asymmetry']:.2g}  Co {r['max_courant']:.2g}"
                            )
                            if "ux_max" in r
                            else ""
                        )
                        print(
                            f"  nuMax {nu:<5g} nCorr {nc}  dt {dt:9.3g} s  {tag:8s} {r['reason']}{extra}  "
                            f"[{r['execution_time_s']} s CPU, load {r['load_avg_1min'][0]}]",
                            flush=True,
                        )
                        if r["stable"] is None:
                            break
                        if r["stable"]:
                            chain.append(r)
                            if len(chain) >= args.confirm:
                                if accuracy is None:
                                    break
                                a, b = chain[-2]["ux_max"], chain[-1]["ux_max"]
                                if abs(a - b) < accuracy * b:
                                    converged = True
                                    break
                        else:
                            unstable = dt
                            stable_above += [c["dt"] for c in chain]
                            chain = []
                        dt /= 2
                    # the largest step below which every step tried was stable
                    largest = chain[0]["dt"] if len(chain) >= args.confirm else None
                    est = dx * dx / (2 * nu)
                    row = {
                        "cells": ny,
                        "nuMax": nu,
                        "nCorrectors": nc,
                        "dx": dx,
                        "explicit_dx2_over_2nu": est,
                        "largest_stable_dt": largest,
                        "smallest_unstable_dt": unstable,
                        "stable_above_an_unstable_step": stable_above,
                        "no_instability_up_to_dt_max": largest == args.dt_max and unstable is None,
                        "ratio": largest / est if largest else None,
                    }
                    if accuracy is not None and converged:
                        fine = chain[-1]
                        tol = accuracy * fine["ux_max"]
                        acc = max(c["dt"] for c in chain if abs(c["ux_max"] - fine["ux_max"]) < tol)
                        row.update(
                            accurate_dt=acc,
                            accurate_ratio=acc / est,
                            accuracy=accuracy,
                            finest_dt=fine["dt"],
                            finest_ux_max=fine["ux_max"],
                        )
                    table.append(row)
        print()
        print(
            f"{'cells':>5s} {'nuMax':>6s} {'nCorr':>5s} {'dx [m]':>9s} {'dx2/(2nuMax)':>13s} {'largest stable':>15s} "
            f"{'smallest unst.':>15s} {'ratio':>8s} {'accurate dt':>12s} {'ratio':>8s}"
        )
        for t in table:
            f = lambda v, fmt="{:.3g}": fmt.format(v) if v else "-"  # noqa: E731
            ge = ">=" if t["no_instability_up_to_dt_max"] else ""
            print(
                f"{t['cells']:5d} {t['nuMax']:6g} {t['nCorrectors']:5d} {t['dx']:9.4g} "
                f"{t['explicit_dx2_over_2nu']:13.3g} "
                f"{ge + f(t['largest_stable_dt']):>15s} {f(t['smallest_unstable_dt']):>15s} "
                f"{ge + f(t['ratio']):>8s} {f(t.get('accurate_dt')):>12s} {f(t.get('accurate_ratio')):>8s}"
            )
        if args.json:
            args.json.parent.mkdir(parents=True, exist_ok=True)
            args.json.write_text(
                json.dumps(
                    {
                        "command": " ".join([Path(sys.argv[0]).name, *sys.argv[1:]]),
                        "cases": cases,
                        "solver": SOLVER,
                        "end": args.end,
                        "outer": args.outer,
                        "secondary_max": args.secondary_max,
                        "asymmetry_max": args.asymmetry_max,
                        "p_tol": args.p_tol,
                        "u_tol": args.u_tol,
                        "coeff": args.coeff,
                        "accuracy": args.accuracy,
                        "table": table,
                        "runs": rows,
                    },
                    indent=1,
                )
            )
    finally:
        shutil.rmtree(work, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
