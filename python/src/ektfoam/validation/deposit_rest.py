"""Is a deposit at rest, and is its pressure the weight of the grains? (issue 22)

Instruments for any finished free-surface granular case on a structured 2D grid (the planar
and axisymmetric column collapses): at every written time, from ``alpha.granular``, ``U`` and
``p`` (interFoam's pressure in Pa, ``p = 0`` at the atmosphere), with ``rho`` the granular
phase's bulk density and ``g = |g|``:

- the **kinetic energy** of the grains, ``E = sum 1/2 rho alpha |U|^2 dV``;
- the **interior speed**: median and maximum ``|U|`` over the deposit's interior cells
  (``alpha > alpha_interior``, default 0.99);
- the **lithostatic pressure** of each cell, the weight of the grains above it,
  ``p_lith = rho g (sum_{cells above} alpha dy + alpha dy / 2)``, and the solver's ``p``
  against it in the cells deeper than ``deep_cells`` cells of grains (default 2): the count
  with ``p <= 0``, the minimum and the median of ``p / p_lith``;
- per deposit column (thickness ``h = sum alpha dy >= column_cells`` cells), the
  **depth-averaged pressure** ``sum alpha p dy / h`` against ``rho g h / 2``, the mean of a
  lithostatic column (exact on a column of full cells with ``p`` at the cell centres).

The validations of the collapses (:mod:`.column_collapse`, :mod:`.column_collapse_axisymmetric`)
check these over the last part of the run (:func:`rest_checks`); ``ektfoam rest CASE`` prints
the history and draws it (:func:`plot_rest`).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..cases.read import as_float, cell_centres, dictionary, scalar_field, vector_field
from .report import Check

__all__ = [
    "RestState",
    "RestHistory",
    "granular_density",
    "gravity",
    "rest_state",
    "rest_history",
    "rest_checks",
    "plot_rest",
    "format_history",
]

PHASE = "alpha.granular"


@dataclass(frozen=True)
class RestState:
    """The deposit at one written time (see the module docstring for the definitions)."""

    time: float  #: [s]
    kinetic_energy: float  #: [J per unit depth (planar) or J (axisymmetric, full revolution)]
    interior_cells: int  #: cells with alpha > alpha_interior
    median_speed: float  #: over the interior cells [m/s]
    max_speed: float  #: over the interior cells [m/s]
    deep_cells: int  #: cells under more than deep_cells cells of grains
    deep_nonpositive: int  #: of those, cells with p <= 0
    deep_p_min: float  #: minimum p over the deep cells [Pa]
    deep_p_ratio: float  #: median of p / p_lith over the deep cells [-]
    columns: int  #: deposit columns (h >= column_cells cells)
    column_p_error: float  #: max over deposit columns of |mean p / (rho g h / 2) - 1| [-]
    column_p_ratio_range: tuple[float, float]  #: (min, max) of mean p / (rho g h / 2) [-]
    x: np.ndarray = field(repr=False)  #: centres of the deposit columns [m]
    column_p_ratio: np.ndarray = field(repr=False)  #: mean p / (rho g h / 2) per deposit column


@dataclass
class RestHistory:
    """:class:`RestState` at every written time of a case, and the scales of the scene."""

    case: Path
    states: list[RestState]
    velocity_scale: float  #: sqrt(g H0) [m/s]
    time_scale: float  #: sqrt(H0/g) [s]

    def array(self, name: str) -> np.ndarray:
        """One attribute of every state, as an array in time order."""
        return np.array([getattr(s, name) for s in self.states], dtype=float)

    @property
    def times(self) -> np.ndarray:
        return self.array("time")

    def late(self, fraction: float) -> np.ndarray:
        """Mask of the written times in the last ``fraction`` of the run."""
        t = self.times
        return t >= t[0] + (1.0 - fraction) * (t[-1] - t[0]) - 1e-12 * max(abs(t[-1]), 1.0)


def granular_density(case: str | Path, phase: str = "granular") -> float:
    """The granular phase's bulk density ``rho`` [kg/m3] from ``constant/transportProperties``."""
    path = Path(case) / "constant" / "transportProperties"
    sub = dictionary(path).get(phase)
    if not isinstance(sub, dict) or "rho" not in sub:
        raise ValueError(f"{path}: no {phase}/rho (the bulk density of the granular phase)")
    return as_float(sub["rho"], f"{path}: {phase}/rho")


def gravity(case: str | Path) -> np.ndarray:
    """``constant/g`` as a vector [m/s2]; the collapses need it along -y."""
    path = Path(case) / "constant" / "g"
    g = np.asarray(dictionary(path)["value"], float).ravel()
    if g.size != 3 or not np.all(np.isfinite(g)):
        raise ValueError(f"{path}: value must be a finite vector, got {g!r}")
    if abs(g[0]) > 1e-12 * abs(g[1]) or abs(g[2]) > 1e-12 * abs(g[1]) or not g[1] < 0:
        raise ValueError(f"{path}: the deposit instruments need gravity along -y, got {tuple(g)}")
    return g


def _grid(C: np.ndarray):
    from .column_collapse import grid_levels

    xs, ix = grid_levels(C[0])
    ys, iy = grid_levels(C[1])
    if xs.size * ys.size != C.shape[1]:
        raise ValueError(f"not a structured 2D grid ({xs.size} x {ys.size} != {C.shape[1]} cells)")
    return xs, ix, ys, iy


def _edges(c: np.ndarray, start: float = 0.0) -> np.ndarray:
    return np.concatenate([[start], 0.5 * (c[1:] + c[:-1]), [c[-1] + 0.5 * (c[-1] - c[-2])]])


def rest_state(
    case: str | Path,
    time: str,
    *,
    C: np.ndarray | None = None,
    rho: float | None = None,
    g: float | None = None,
    axisymmetric: bool = False,
    alpha_interior: float = 0.99,
    deep_cells: float = 2.0,
    column_cells: float = 2.0,
) -> RestState:
    """The deposit's motion and pressure at ``time`` (module docstring).

    ``axisymmetric`` weights volumes by the ring ``2 pi r dr dy`` (wedge meshes about x = 0).
    """
    case = Path(case)
    if C is None:
        C = cell_centres(case, "0")
    rho = granular_density(case) if rho is None else rho
    g = float(-gravity(case)[1]) if g is None else g
    n = C.shape[1]
    alpha = np.clip(scalar_field(case, time, PHASE, n), 0.0, 1.0)
    U = vector_field(case, time, "U", n)
    p = scalar_field(case, time, "p", n)
    xs, ix, ys, iy = _grid(C)
    dx = np.diff(_edges(xs))
    dy = np.diff(_edges(ys))
    ring = 2 * np.pi * xs * dx if axisymmetric else dx
    dV = ring[ix] * dy[iy]
    speed2 = np.einsum("ij,ij->j", U, U)
    energy = float(np.sum(0.5 * rho * alpha * speed2 * dV))

    interior = alpha > alpha_interior
    speed = np.sqrt(speed2[interior])

    # grains above each cell: a reverse cumulative sum of alpha dy up each column
    grid = np.zeros((xs.size, ys.size))
    grid[ix, iy] = alpha * dy[iy]
    above = np.cumsum(grid[:, ::-1], axis=1)[:, ::-1] - 0.5 * grid
    overburden = above[ix, iy]
    p_lith = rho * g * overburden
    h_cell = float(np.median(dy))
    deep = interior & (overburden > deep_cells * h_cell)
    ratio = p[deep] / p_lith[deep]

    pgrid = np.zeros_like(grid)
    pgrid[ix, iy] = p
    h = grid.sum(axis=1)
    cols = h >= column_cells * h_cell
    mean_p = (grid * pgrid).sum(axis=1)[cols] / h[cols]
    col_ratio = mean_p / (0.5 * rho * g * h[cols])
    return RestState(
        time=float(time),
        kinetic_energy=energy,
        interior_cells=int(interior.sum()),
        median_speed=float(np.median(speed)) if speed.size else math.nan,
        max_speed=float(speed.max()) if speed.size else math.nan,
        deep_cells=int(deep.sum()),
        deep_nonpositive=int(np.sum(p[deep] <= 0)),
        deep_p_min=float(p[deep].min()) if deep.any() else math.nan,
        deep_p_ratio=float(np.median(ratio)) if ratio.size else math.nan,
        columns=int(cols.sum()),
        column_p_error=float(np.max(np.abs(col_ratio - 1))) if col_ratio.size else math.nan,
        column_p_ratio_range=(float(col_ratio.min()), float(col_ratio.max())) if col_ratio.size else (math.nan,) * 2,
        x=xs[cols],
        column_p_ratio=col_ratio,
    )


def rest_history(case: str | Path, *, axisymmetric: bool | None = None, **options: float) -> RestHistory:
    """:func:`rest_state` at every written time after 0 that has ``alpha.granular``, ``U`` and ``p``."""
    from foamlib import FoamCase

    from .column_collapse import read_column

    case = Path(case)
    col = read_column(case)
    axis = col.geometry == "axisymmetric" if axisymmetric is None else axisymmetric
    C = cell_centres(case, "0")
    rho = granular_density(case)
    g = float(-gravity(case)[1])
    states = []
    for t in FoamCase(case):
        if float(t.name) <= 0 or not all((case / t.name / f).is_file() for f in (PHASE, "U", "p")):
            continue
        states.append(rest_state(case, t.name, C=C, rho=rho, g=g, axisymmetric=axis, **options))
    if len(states) < 2:
        raise FileNotFoundError(f"{case}: fewer than two written times with {PHASE}, U and p; run the solver")
    return RestHistory(case, states, math.sqrt(g * col.H0), col.time_scale)


def rest_checks(
    hist: RestHistory,
    *,
    window: float = 0.5,
    energy: float = 1e-6,
    speed: float = 1e-5,
    pressure: float = 0.15,
) -> list[Check]:
    """The deposit at rest over the last ``window`` of the run, and its pressure lithostatic.

    - kinetic energy: its maximum over the window, / its peak over the run, <= ``energy``;
    - interior median speed: its maximum over the window, / sqrt(g H0), <= ``speed``;
    - deep cells with ``p <= 0``: none, at every written time of the window;
    - column pressure: max over the window and the deposit columns of
      ``|mean p / (rho g h/2) - 1|`` <= ``pressure``.
    """
    E = hist.array("kinetic_energy")
    late = hist.late(window)
    t0 = float(hist.times[late][0])
    when = f"t >= {t0 / hist.time_scale:.3g} sqrt(H0/g)"
    e_ratio = float(E[late].max() / E.max()) if E.max() > 0 else 0.0
    med = hist.array("median_speed")[late]
    v_ratio = float(np.nanmax(med) / hist.velocity_scale) if np.isfinite(med).any() else math.nan
    bad = hist.array("deep_nonpositive")[late]
    pmin = float(np.nanmin(hist.array("deep_p_min")[late]))
    perr = hist.array("column_p_error")[late]
    worst = int(np.nanargmax(perr)) if np.isfinite(perr).any() else 0
    lo, hi = hist.states[int(np.nonzero(late)[0][worst])].column_p_ratio_range
    return [
        Check(
            "deposit kinetic energy / peak",
            float(E[late].max()),
            float(E.max()),
            e_ratio,
            energy,
            note=f"max of sum 1/2 rho alpha |U|^2 dV over {when}, against its peak over the run",
        ),
        Check(
            "deposit interior median speed",
            float(np.nanmax(med)),
            hist.velocity_scale,
            v_ratio,
            speed,
            unit="sqrt(g H0)",
            note=f"largest median |U| over the cells alpha > 0.99, {when}",
        ),
        Check(
            "deep deposit cells with p <= 0",
            float(bad.sum()),
            0.0,
            float(bad.max()),
            0.0,
            unit="cells",
            note=f"cells under > 2 cells of grains, worst written time of {when}; min p {pmin:.4g} Pa",
        ),
        Check(
            "deposit column pressure / (rho g h/2)",
            float(np.nanmax(perr)),
            0.0,
            float(np.nanmax(perr)),
            pressure,
            note=f"depth-averaged p of each column (h >= 2 cells) against the lithostatic mean, worst over "
            f"{when}: ratios {lo:.3g} .. {hi:.3g}",
        ),
    ]


def format_history(hist: RestHistory) -> str:
    """The history as a table, one row per written time."""
    head = (
        f"{'t/t0':>7} {'E [J]':>10} {'med|U|/v0':>10} {'max|U|/v0':>10} {'p<=0':>6} {'deep':>6} "
        f"{'p_min[Pa]':>10} {'p/p_lith':>9} {'col err':>8}"
    )
    rows = [head]
    v0 = hist.velocity_scale
    for s in hist.states:
        rows.append(
            f"{s.time / hist.time_scale:7.3f} {s.kinetic_energy:10.3e} {s.median_speed / v0:10.2e} "
            f"{s.max_speed / v0:10.2e} {s.deep_nonpositive:6d} {s.deep_cells:6d} {s.deep_p_min:10.4g} "
            f"{s.deep_p_ratio:9.4f} {s.column_p_error:8.3f}"
        )
    return "\n".join(rows)


def plot_rest(histories: Sequence[tuple[str, RestHistory]], path: Path) -> Path:
    """Kinetic energy / peak, interior median and maximum speed / sqrt(g H0), the worst
    column-pressure error and the minimum deep pressure / rho g H0 against t / sqrt(H0/g)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(2, 2, figsize=(10, 6.5), constrained_layout=True)
    for label, h in histories:
        t = h.times / h.time_scale
        E = h.array("kinetic_energy")
        (line,) = ax[0, 0].semilogy(t, E / E.max(), "-", label=label)
        c = line.get_color()
        ax[0, 1].semilogy(t, h.array("median_speed") / h.velocity_scale, "-", color=c, label=f"{label} median")
        ax[0, 1].semilogy(t, h.array("max_speed") / h.velocity_scale, ":", color=c)
        ax[1, 0].semilogy(t, np.maximum(h.array("column_p_error"), 1e-6), "-", color=c, label=label)
        rho_g_H = h.velocity_scale**2 * granular_density(h.case)
        ax[1, 1].plot(t, h.array("deep_p_min") / rho_g_H, "-", color=c, label=label)
    ax[0, 0].axhline(1e-6, color="k", lw=0.8, ls="--")
    ax[0, 0].set_ylabel("kinetic energy / peak")
    ax[0, 1].axhline(1e-5, color="k", lw=0.8, ls="--")
    ax[0, 1].set_ylabel(r"interior $|U| / \sqrt{g H_0}$ (solid median, dotted max)")
    ax[1, 0].axhline(0.15, color="k", lw=0.8, ls="--")
    ax[1, 0].set_ylabel(r"max column $|\bar p / (\rho g h/2) - 1|$")
    ax[1, 1].axhline(0.0, color="k", lw=0.8, ls="--")
    ax[1, 1].set_ylabel(r"min deep $p / (\rho g H_0)$")
    for a in ax.flat:
        a.set_xlabel(r"$t / \sqrt{H_0/g}$")
        a.grid(alpha=0.3)
    ax[0, 0].legend(fontsize=8)
    fig.suptitle("deposit at rest? (dashed: the checks' limits)", fontsize=10)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


# --- ektfoam rest CASE [CASE ...] ------------------------------------------------------------


def add_arguments(parser) -> None:
    parser.add_argument("cases", type=Path, nargs="+", help="finished collapse cases (structured 2D grid)")
    parser.add_argument(
        "--output", type=Path, default=None, help="folder for rest.png (default: the first case's validation/)"
    )
    parser.add_argument("--window", type=float, default=0.5, help="last fraction of the run the checks cover")


def run(args) -> int:
    from .report import all_passed, format_table

    histories = []
    ok = True
    for case in args.cases:
        hist = rest_history(case)
        histories.append((case.name, hist))
        print(f"{case}: deposit history (v0 = sqrt(g H0) = {hist.velocity_scale:.4g} m/s)")
        print(format_history(hist))
        checks = rest_checks(hist, window=args.window)
        print(format_table(checks, title=f"{case}: at rest over the last {args.window:g} of the run?"))
        ok = ok and all_passed(checks)
    out = args.output if args.output is not None else args.cases[0] / "validation"
    print("figure:", plot_rest(histories, Path(out) / "rest.png"))
    return 0 if ok else 1
