r"""``ektfoam sweep CASE``: the numerical rheometer.

Clones a plane-shear case (``kind planeShear``, e.g. ``tutorials/planeShear``) once per wall
speed into an output folder -- the source case is never modified --, chooses the top-wall speed
from a target inertial number, :math:`U_w = I H \sqrt{P/\rho_p}/d`, runs the solver to steady
state, validates each run with :mod:`ektfoam.validation.plane_shear` and collects the measured
:math:`\mu = \tau_w/P` and volume fraction against the theory.

Time stepping per run: ``deltaT = min(t_v/10, dx/U_w)``, with the viscous time
:math:`t_v = H^2/\nu_{eff}`, :math:`\nu_{eff} = \mu(I) P/(\rho \dot\gamma)` (it spans five
decades between I = 1e-3 and 0.5), and the along-flow Courant number of the cyclic cell(s)
``U_w deltaT/dx <= 1`` (at Courant numbers of tens the PISO loop of the one-cell periodic column
is unstable even at the exact steady state).

* ``--initial linear`` (default): the run starts from the linear (simple-shear) profile and the
  sweep measures the model's steady response; at most 200 steps (the case's steady-state
  condition stops it after a few).
* ``--initial rest``: the layer starts at rest, as in the tutorial. Perturbations of simple shear
  decay on :math:`t_r = t_v/(\pi^2 n)` with :math:`n = d\ln\mu/d\ln I`, and n -> 0 as I -> 0 on
  the EKT curve (mu - mu_s ~ I^2): ``endTime = 30 t_r``, practical for I >~ 0.03 only (at
  I = 1e-3, n ~ 2e-5 would need ~1e6 steps).
"""

from __future__ import annotations

import argparse
import json
import math
import os
import time
from concurrent.futures import ThreadPoolExecutor, as_completed
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np

from ektfoam.cases import clone, read
from ektfoam.cases.runner import CaseError, run_application
from ektfoam.studies import budget
from ektfoam.validation import plane_shear
from ektfoam.validation.report import all_passed
from ektfoam.validation.spec import read_spec

__all__ = [
    "SweepPoint",
    "target_inertial_numbers",
    "prepare_point",
    "run_point",
    "sweep",
    "format_sweep",
    "plot_sweep",
    "add_arguments",
    "run",
]


@dataclass
class SweepPoint:
    """One run of the sweep and what it measured."""

    I_target: float
    case: str
    U_w: float = float("nan")
    deltaT: float = float("nan")
    endTime: float = float("nan")
    nuMax: float = float("nan")  # the cap set for this run (nan: the template's)
    I: float = float("nan")  # nominal I of the finished case (from its files)
    mu_sim: float = float("nan")  # tau_w/P, top wall
    mu_theory: float = float("nan")
    mu_error: float = float("nan")
    nu_sim: float = float("nan")  # mean of the written volume fraction
    nu_theory: float = float("nan")
    nu_error: float = float("nan")
    time_to_steady: float = float("nan")  # simulated time when the run stopped [s]
    steps: int = 0
    wall_time: float = float("nan")  # [s], preparation + solver + validation
    checks_passed: int = 0
    checks_total: int = 0
    passed: bool = False
    error: str = ""


def target_inertial_numbers(n: int, I_min: float, I_max: float) -> np.ndarray:
    """``n`` inertial numbers spaced evenly in log between ``I_min`` and ``I_max`` (both included).

    Examples
    --------
    >>> target_inertial_numbers(3, 1e-3, 1e-1).round(12).tolist()
    [0.001, 0.01, 0.1]
    """
    if n < 1:
        raise ValueError(f"--speeds {n}: need at least 1 wall speed")
    if not (0 < I_min <= I_max):
        raise ValueError(f"--I-min {I_min} / --I-max {I_max}: need 0 < I-min <= I-max")
    if n == 1:
        return np.array([I_min])
    return np.logspace(math.log10(I_min), math.log10(I_max), n)


def read_cell_x(case: Path) -> np.ndarray:
    """x of the cell centres (postProcess writeCellCentres at time 0)."""
    if not (case / "0" / "C").is_file():
        run_application("postProcess", case, ["-func", "writeCellCentres", "-time", "0"], log="log.writeCellCentres")
    return read.cell_centres(case, "0")[0]


def _log_slope(ref: plane_shear.Reference, I: float) -> float:
    """n = dln(mu)/dln(I) at I by a central difference of the reference curve."""
    h = 1e-3
    lo, hi = ref.mu(np.asarray(I * math.exp(-h))), ref.mu(np.asarray(I * math.exp(h)))
    return float((math.log(hi) - math.log(lo)) / (2 * h))


def prepare_point(
    template: Path,
    dst: Path,
    I_target: float,
    spec: dict[str, Any],
    initial: str = "linear",
    cap_ratio: float | None = None,
) -> SweepPoint:
    """Clone ``template`` to ``dst``, mesh it and set wall speed, initial field and time stepping.

    With ``regularisation cap`` and ``cap_ratio > 0``, ``nuMax`` is set to ``cap_ratio`` times the
    nominal nu_eff of the run (nu_eff spans five decades over a sweep: a fixed cap can bind at the
    nominal state at low I); ``cap_ratio = 0`` keeps the template's. Default (None): 0 from the
    linear profile, 50 from rest.

    From rest the deltaT is also bounded by H^2/(2 nuMax) (the momentum diffusion time of the
    resting, capped layer): at I <= 0.06 runs from rest with the tutorial's nuMax = 1e2 and
    deltaT = t_v/10 diverged (a growing Uy/p mode, the layer ending at nuMin), while a cap of
    50 nu_eff with this bound (deltaT = t_v/100) converged from I = 0.03 to 0.5.
    """
    if cap_ratio is None:
        cap_ratio = 50.0 if initial == "rest" else 0.0
    if not (cap_ratio >= 0 and math.isfinite(cap_ratio)):
        raise ValueError(f"--cap-ratio {cap_ratio}: must be >= 0 (0 keeps the case's nuMax)")
    point = SweepPoint(I_target=float(I_target), case=str(dst))
    clone.clone_case(template, dst, overwrite=True)
    run_application("blockMesh", dst)
    clone.restore_0(dst)
    spec = {**plane_shear.DEFAULTS, **spec}
    top, bottom = spec["topPatch"], spec["bottomPatch"]
    setup = plane_shear.read_setup(dst, spec, time="0")
    if not math.isfinite(setup.I):
        raise ValueError(
            f"{template}/constant/transportProperties: the sweep needs d, rho_p and rho "
            "(granularMuICoeffs) to turn I into a wall speed"
        )
    u_bottom = float(read.patch_value(dst, "0", "U", bottom).reshape(-1, 3)[0, 0])
    U_w = plane_shear.wall_speed(I_target, setup.H, setup.d, setup.pressure, setup.rho_p)
    for folder in ("0", "0.orig"):
        clone.set_patch_value(dst / folder / "U", top, [u_bottom + U_w, 0.0, 0.0])
    setup.U_w = U_w
    ref = plane_shear.reference(setup)
    gamma = setup.shear_rate
    nu_eff = ref.mu_at_setup * setup.p_kinematic / gamma
    t_v = plane_shear.viscous_time(setup.H, nu_eff)
    C0 = read.mesh_points(dst)[:, 0]
    nx = max(1, len(np.unique(np.round(read_cell_x(dst), 12))))
    dx = (C0.max() - C0.min()) / nx
    deltaT = min(t_v / 10, dx / U_w)
    tp = dst / "constant" / "transportProperties"
    if cap_ratio > 0 and str(setup.coeffs.get("regularisation", "")) == "cap":
        nu_max = float(f"{cap_ratio * nu_eff:.6g}")
        nu_min = read.as_float(setup.coeffs.get("nuMin", 0.0), f"{tp}: granularMuICoeffs.nuMin")
        if not nu_max > nu_min:
            raise ValueError(
                f"{tp}: nuMax = {cap_ratio:g} x nu_eff = {nu_max:g} m2/s at I = {I_target:g} "
                f"is not above nuMin = {nu_min:g}; lower nuMin or raise --cap-ratio"
            )
        clone.set_entries(tp, {"granularMuICoeffs/nuMax": nu_max})
        point.nuMax = nu_max
    if initial == "linear":
        end = 200 * deltaT
        C = read.cell_centres(dst, "0")
        ux = u_bottom + U_w * (C[1] - setup.y_bottom) / setup.H
        clone.set_internal_field(dst / "0" / "U", np.column_stack([ux, np.zeros_like(ux), np.zeros_like(ux)]))
    elif initial == "rest":
        n = max(_log_slope(ref, setup.I), 1e-12)
        t_r = t_v / (math.pi**2 * n)
        end = 30 * t_r
        nu_cap = (
            point.nuMax
            if math.isfinite(point.nuMax)
            else read.as_float(setup.coeffs.get("nuMax", math.inf), f"{tp}: granularMuICoeffs.nuMax")
        )
        deltaT = min(deltaT, 0.5 * setup.H**2 / nu_cap)
    else:
        raise ValueError(f"--initial {initial!r}: use 'linear' or 'rest'")
    for name in ("C", "Cx", "Cy", "Cz"):
        (dst / "0" / name).unlink(missing_ok=True)
    # Time values written with enough digits to tell deltaT apart from endTime.
    clone.set_entries(
        dst / "system" / "controlDict",
        {
            "deltaT": float(f"{deltaT:.6g}"),
            "endTime": float(f"{end:.6g}"),
            "writeControl": "runTime",
            "writeInterval": float(f"{end:.6g}"),
            "timePrecision": 12,
        },
    )
    point.U_w, point.deltaT, point.endTime = U_w, float(f"{deltaT:.6g}"), float(f"{end:.6g}")
    return point


def run_point(point: SweepPoint, spec: dict[str, Any], timeout: float | None = None) -> SweepPoint:
    """Run the prepared case of ``point`` and fill in the measurements (never raises)."""
    if point.error:
        return point
    t0 = time.perf_counter()
    dst = Path(point.case)
    try:
        app = str(read.dictionary(dst / "system" / "controlDict").get("application", "pimpleFoam"))
        run_application(app, dst, timeout=timeout)
        spec = {**plane_shear.DEFAULTS, **spec}
        setup = plane_shear.read_setup(dst, spec)
        result = plane_shear.read_result(dst, spec)
        ref = plane_shear.reference(setup)
        checks = plane_shear.compare(setup, result, ref, spec)
        (dst / "validation").mkdir(exist_ok=True)
        (dst / "validation" / "results.json").write_text(
            json.dumps([dict(c.__dict__, passed=c.passed) for c in checks], indent=1, default=float)
        )
        point.I = setup.I
        point.mu_sim = result.tau_top / setup.p_kinematic
        point.mu_theory = ref.mu_at_setup
        point.mu_error = abs(point.mu_sim - point.mu_theory) / point.mu_theory
        if ref.alpha is not None:
            point.nu_theory = float(ref.alpha(np.asarray(setup.I)))
            if "alpha" in result.fields:
                point.nu_sim = float(np.mean(result.fields["alpha"]))
                point.nu_error = abs(point.nu_sim - point.nu_theory) / point.nu_theory
        if result.log is not None:
            point.time_to_steady = result.log.last_time
            point.steps = int(result.log.times.size)
        point.checks_passed = sum(c.passed for c in checks)
        point.checks_total = len(checks)
        point.passed = all_passed(checks)
        if not point.passed:
            point.error = "failed: " + ", ".join(c.quantity for c in checks if not c.passed)
    except (CaseError, OSError, ValueError, KeyError) as exc:
        point.error = f"{type(exc).__name__}: {str(exc).splitlines()[0]}"
    point.wall_time = time.perf_counter() - t0
    return point


def sweep(
    case: str | os.PathLike[str],
    output: str | os.PathLike[str],
    *,
    speeds: int = 10,
    I_min: float = 1e-3,
    I_max: float = 0.5,
    jobs: int = 2,
    initial: str = "linear",
    cap_ratio: float | None = None,
    progress: bool = True,
    timeout: float | None = None,
    force: bool = False,
) -> tuple[list[SweepPoint], plane_shear.Reference]:
    """Run the sweep; returns the points (in increasing I) and the reference curve.

    Before anything is cloned the size is printed and a case above
    :data:`ektfoam.studies.budget.MAX_CELLS` cells is refused unless ``force``.
    """
    from tqdm import tqdm

    case, output = Path(case).resolve(), Path(output).resolve()
    spec = read_spec(case)
    if spec["kind"] != "planeShear":
        raise ValueError(f"{case}/system/ektValidation: kind {spec['kind']!r}; the sweep needs planeShear")
    if output == case or case in output.parents:
        raise ValueError(f"--output {output} must lie outside the case {case}")
    if jobs < 1:
        raise ValueError(f"-j {jobs}: need at least 1 job")
    if cap_ratio is not None and not (cap_ratio >= 0 and math.isfinite(cap_ratio)):
        raise ValueError(f"--cap-ratio {cap_ratio}: must be >= 0 (0 keeps the case's nuMax)")
    targets = target_inertial_numbers(speeds, I_min, I_max)
    cells = budget.block_cells(case)
    # from the linear profile at most 200 steps a run; from rest the steps follow the relaxation time
    steps = 200 if initial == "linear" else None
    label = f"{case} ({'linear' if initial == 'linear' else 'from rest'})"
    budget.check_size(
        "sweep",
        [budget.Planned(label, cells, steps, limit_seconds=timeout, at_most=True) for _ in targets],
        force=force,
        jobs=jobs,
    )
    output.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    points = []
    for k, I in enumerate(tqdm(targets, desc="prepare", unit="case", disable=not progress)):
        dst = output / f"run{k:02d}_I{I:.3e}"
        try:
            points.append(prepare_point(case, dst, float(I), spec, initial, cap_ratio))
        except CaseError as exc:  # a failed blockMesh/postProcess: report it as a failed run
            points.append(
                SweepPoint(I_target=float(I), case=str(dst), error=f"preparation failed: {str(exc).splitlines()[0]}")
            )
    with ThreadPoolExecutor(max_workers=jobs) as pool:
        futures = [pool.submit(run_point, p, spec, timeout) for p in points]
        for _ in tqdm(as_completed(futures), total=len(futures), desc="run", unit="case", disable=not progress):
            pass
    points = [f.result() for f in futures]
    prepared = [p for p in points if not p.error.startswith("preparation failed")]
    if not prepared:
        raise ValueError(f"{case}: no run could be prepared; first: {points[0].error} (logs in {points[0].case})")
    setup = plane_shear.read_setup(prepared[0].case, spec, time="0")
    ref = plane_shear.reference(setup)
    elapsed = time.perf_counter() - t0
    (output / "sweep.json").write_text(
        json.dumps(
            {
                "case": str(case),
                "initial": initial,
                "jobs": jobs,
                "cap_ratio": cap_ratio,
                "elapsed": elapsed,
                "reference": ref.name,
                "points": [asdict(p) for p in points],
            },
            indent=1,
            default=float,
        )
    )
    return points, ref


def format_sweep(points: list[SweepPoint], tolerance: float) -> str:
    """The sweep's table (I, mu_sim, mu_theory, rel err, nu_sim, nu_theory, rel err, ...)."""
    head = (
        "I",
        "mu_sim",
        "mu_theory",
        "rel err",
        "nu_sim",
        "nu_theory",
        "rel err",
        "t_steady [s]",
        "steps",
        "wall [s]",
        "checks",
    )

    def g(x: float, f: str = ".6g") -> str:
        return "nan" if not math.isfinite(x) else format(x, f)

    rows = [
        (
            g(p.I_target, ".4e"),
            g(p.mu_sim),
            g(p.mu_theory),
            g(p.mu_error, ".2e"),
            g(p.nu_sim),
            g(p.nu_theory),
            g(p.nu_error, ".2e"),
            g(p.time_to_steady, ".4g"),
            str(p.steps),
            g(p.wall_time, ".1f"),
            f"{p.checks_passed}/{p.checks_total}" + ("" if p.passed else " FAIL"),
        )
        for p in points
    ]
    widths = [max(len(r[i]) for r in (head, *rows)) for i in range(len(head))]
    out = ["  ".join(h.ljust(w) for h, w in zip(head, widths)), "  ".join("-" * w for w in widths)]
    out += ["  ".join(v.ljust(w) for v, w in zip(r, widths)) for r in rows]
    mu_err = [p.mu_error for p in points]
    nu_err = [p.nu_error for p in points if math.isfinite(p.nu_error)]
    worst = max(mu_err) if all(math.isfinite(e) for e in mu_err) else float("inf")
    out.append(
        f"max relative error: mu {g(worst, '.3e')} (tolerance {tolerance:g})"
        + (f", nu {max(nu_err):.3e}" if nu_err else "")
    )
    for p in points:
        if p.error:
            out.append(f"  I = {p.I_target:.4e}: {p.error} ({p.case})")
    return "\n".join(out)


def plot_sweep(
    points: list[SweepPoint],
    ref: plane_shear.Reference,
    path: str | os.PathLike[str],
    title: str = "",
    tolerance: float | None = None,
) -> Path:
    """PNG: simulated (I, mu) and (I, nu) on the theory curves, with the relative errors."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    I = np.array([p.I for p in points])
    ok = np.isfinite(I)
    lo, hi = (np.nanmin(I[ok]), np.nanmax(I[ok])) if ok.any() else (1e-3, 1.0)
    grid = np.logspace(math.log10(lo) - 0.5, math.log10(hi) + 0.3, 300)
    alpha_ref = ref.alpha
    has_nu = alpha_ref is not None
    fig, ax = plt.subplots(
        2,
        2 if has_nu else 1,
        figsize=(10 if has_nu else 5.5, 6.4),
        sharex=True,
        squeeze=False,
        gridspec_kw={"height_ratios": [3, 1.3]},
        constrained_layout=True,
    )
    mu = np.array([p.mu_sim for p in points])
    ax[0, 0].semilogx(grid, ref.mu(grid), "k-", lw=1, label=ref.name)
    ax[0, 0].semilogx(I, mu, "o", mfc="none", label=r"simulated $\tau_w/P$")
    ax[0, 0].set(ylabel=r"$\mu = \tau/P$", title=r"$\mu(I)$")
    ax[0, 0].legend(fontsize=8)
    ax[1, 0].loglog(I, [max(p.mu_error, 1e-17) for p in points], "o-", ms=4)
    if tolerance is not None:
        ax[1, 0].axhline(tolerance, color="r", ls="--", lw=1, label=f"tolerance {tolerance:g}")
        ax[1, 0].legend(fontsize=8)
    ax[1, 0].set(xlabel="$I$", ylabel="rel. error")
    if alpha_ref is not None:
        nu = np.array([p.nu_sim for p in points])
        ax[0, 1].semilogx(grid, alpha_ref(grid), "k-", lw=1, label="EKT $\\nu(I)$")
        ax[0, 1].semilogx(I, nu, "o", mfc="none", label="simulated (alpha field)")
        ax[0, 1].set(ylabel=r"volume fraction $\nu$", title=r"$\nu(I)$")
        ax[0, 1].legend(fontsize=8)
        ax[1, 1].loglog(
            I, [max(p.nu_error, 1e-17) if math.isfinite(p.nu_error) else np.nan for p in points], "o-", ms=4
        )
        ax[1, 1].set(xlabel="$I$", ylabel="rel. error")
    if title:
        fig.suptitle(title, fontsize=10)
    path = Path(path)
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


# --------------------------------------------------------------------------- command line
def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("case", type=Path, help="plane-shear case to clone (system/ektValidation kind planeShear)")
    parser.add_argument(
        "--speeds", type=int, default=10, metavar="N", help="number of wall speeds, log-spaced in I (default 10)"
    )
    parser.add_argument(
        "--I-min",
        dest="I_min",
        type=float,
        default=1e-3,
        help="smallest inertial number I = gammaDot d / sqrt(P/rho_p) (default 1e-3)",
    )
    parser.add_argument("--I-max", dest="I_max", type=float, default=0.5, help="largest inertial number (default 0.5)")
    parser.add_argument(
        "--output",
        type=Path,
        default=None,
        help="folder for the cloned runs, sweep.png and sweep.json (default ./<case name>-sweep)",
    )
    parser.add_argument("-j", "--jobs", type=int, default=2, help="cases run at once (default 2)")
    parser.add_argument(
        "--initial",
        choices=("linear", "rest"),
        default="linear",
        help="initial velocity: the linear simple-shear profile (default) or rest "
        "(rest is slow for I < 0.03: the approach to steady state scales like "
        "1/(dln mu/dln I))",
    )
    parser.add_argument(
        "--cap-ratio",
        dest="cap_ratio",
        type=float,
        default=None,
        help="with regularisation cap: nuMax = RATIO x the run's nominal nu_eff; "
        "0 keeps the case's nuMax (default: 0 with --initial linear, 50 with "
        "--initial rest; the validation warns when the cap binds at the "
        "nominal state, e.g. nuMax 1e2 below I ~ 3e-6)",
    )
    parser.add_argument("--timeout", type=float, default=None, help="seconds allowed per solver run")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")
    budget.add_force_argument(parser, "plane-shear case")


def resolve_outputs(args: argparse.Namespace) -> None:
    """The default ``--output`` (./<case name>-sweep), checked by the entry point before the work."""
    if args.output is None:
        args.output = Path.cwd() / f"{Path(args.case).resolve().name}-sweep"


def run(args: argparse.Namespace) -> int:
    resolve_outputs(args)
    case = Path(args.case)
    if not case.is_dir():
        raise FileNotFoundError(f"{case}: no such case folder")
    output = args.output
    t0 = time.perf_counter()
    points, ref = sweep(
        case,
        output,
        speeds=args.speeds,
        I_min=args.I_min,
        I_max=args.I_max,
        jobs=args.jobs,
        initial=args.initial,
        cap_ratio=args.cap_ratio,
        progress=not args.no_progress,
        timeout=args.timeout,
        force=args.force,
    )
    elapsed = time.perf_counter() - t0
    spec = {**plane_shear.DEFAULTS, **read_spec(case)}
    tol = float(spec["muTolerance"])
    png = plot_sweep(
        points,
        ref,
        Path(output) / "sweep.png",
        title=f"ektfoam sweep {case.name}: {len(points)} runs, {ref.name}, initial {args.initial}",
        tolerance=tol,
    )
    print(f"ektfoam sweep {case} ({ref.name}; initial {args.initial}; -j {args.jobs})")
    print(format_sweep(points, tol))
    print(f"wall time {elapsed:.1f} s; runs and plots in {output} ({png.name})")
    bad = [p for p in points if not (math.isfinite(p.mu_error) and p.mu_error <= tol) or not p.passed]
    return 1 if bad else 0
