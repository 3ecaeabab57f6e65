"""The size of a study before it starts: cells, an estimated time, a limit; duplicated values.

Every study that runs OpenFOAM cases (``collapse-sweep``, ``rest-study``, ``sweep``,
``extremes``, ``nonlocal-tutorials``, ``wellposedness-experiment``) plans its runs first
(:class:`Planned`: the cells of each, and its time steps where they can be told), then calls
:func:`check_size`, which prints one line -- the runs, their cells and the estimated solver
time -- and refuses, before any case is cloned, a run above :data:`MAX_CELLS` cells unless the
command was given ``--force`` (:func:`add_force_argument`). Issue 25, class 9:
``collapse-sweep --aspect 100 --cells 2`` started a 175,500-cell interFoam run, about half a
day, with no word.

Lists of values that each make one run in a folder of its own go through :func:`unique`
first: ``collapse-sweep --aspect 1 1`` made the same folder twice ("Directory not empty").

The estimate: :data:`SECONDS_PER_CELL_STEP` times cells times steps, on one core of the
reference machine (benchmarks/results/rest_cost.json: granularInterFoam on the collapse at
1440, 5760 and 23040 cells took 5.0, 4.3 and 5.3 microseconds per cell and step; pimpleFoam on
10^6 cells about 4, docs/scaling.md). It is a scale, not a promise: a loaded machine takes
two to four times longer.
"""

from __future__ import annotations

import argparse
import math
import os
from collections.abc import Callable, Hashable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, TypeVar

from ektfoam.errors import CommandError

__all__ = [
    "MAX_CELLS",
    "SECONDS_PER_CELL_STEP",
    "Planned",
    "add_force_argument",
    "check_size",
    "duration",
    "unique",
    "block_cells",
    "collapse_cells",
    "collapse_steps",
]

#: the most cells one run of a study may have without ``--force`` (the largest run the docs
#: made with a study is the 64-cell collapse, 23,040 cells; wellposedness-experiment's 128-cell
#: raw run has 32,768)
MAX_CELLS = 50_000
#: [s] solver time per cell and time step, one core of the reference machine (module docstring)
SECONDS_PER_CELL_STEP = 5e-6

T = TypeVar("T")


@dataclass(frozen=True)
class Planned:
    """One run a study is about to start."""

    label: str  #: the run in the user's terms (``--aspect 100 --cells 2``)
    cells: int | None  #: None: cannot be told before the case's own preparation
    steps: int | None = None  #: estimated time steps (None: cannot be told before the run)
    limit_seconds: float | None = None  #: [s] a stated upper bound on its time (a timeout), without steps
    at_most: bool = False  #: ``steps`` is an upper bound, not an estimate

    @property
    def seconds(self) -> float | None:
        """Estimated (or, with ``at_most`` or a timeout, largest) solver time [s]; None: unknown."""
        if self.steps is not None and self.cells is not None:
            return self.cells * self.steps * SECONDS_PER_CELL_STEP
        return self.limit_seconds

    @property
    def bounded(self) -> bool:
        return self.at_most or (self.steps is None and self.limit_seconds is not None)


def add_force_argument(parser: argparse.ArgumentParser, what: str = "run") -> None:
    """The study's ``--force``: run even a case above :data:`MAX_CELLS` cells."""
    parser.add_argument(
        "--force",
        action="store_true",
        help=f"start even a {what} above {MAX_CELLS:,} cells (the size check prints the cells and an "
        "estimated time of every run before starting; without --force it refuses such a run)",
    )


def duration(seconds: float) -> str:
    """``40 s``, ``12 min``, ``14 h``."""
    if not math.isfinite(seconds):
        return "unknown"
    if seconds < 90:
        return f"{max(seconds, 1):.0f} s"
    if seconds < 5400:
        return f"{seconds / 60:.0f} min"
    return f"{seconds / 3600:.1f} h" if seconds < 36000 else f"{seconds / 3600:.0f} h"


def check_size(
    command: str,
    runs: Sequence[Planned],
    *,
    force: bool,
    jobs: int = 1,
    limit: int = MAX_CELLS,
    print_line: Callable[..., Any] = print,
) -> None:
    """Print the size of a study's runs; refuse a run above ``limit`` cells without ``--force``.

    Raises
    ------
    CommandError
        A run has more than ``limit`` cells and ``force`` is false. The message names the run,
        its cells, its estimated time, the limit and ``--force``.
    """
    if not runs:
        return
    sized = [r for r in runs if r.cells is not None]
    big = max(sized, key=lambda r: r.cells or 0) if sized else None
    if big is not None and big.cells is not None and big.cells > limit and not force:
        t = big.seconds
        est = f" ({'at most' if big.bounded else 'an estimated'} {duration(t)} on one core)" if t is not None else ""
        raise CommandError(
            f"{big.label}: {big.cells:,} cells{est}, above the limit of {limit:,} cells per run of "
            f"{command}: use fewer cells, or pass --force to run it"
        )
    if sized:
        cells = sorted(r.cells for r in sized if r.cells is not None)
        span = f"{cells[0]:,}" if cells[0] == cells[-1] else f"{cells[0]:,} to {cells[-1]:,}"
        span += " cells" if len(sized) == len(runs) else f" cells ({len(runs) - len(sized)} not known before meshing)"
    else:
        span = "cells not known before meshing"
    known = [t for t in (r.seconds for r in runs) if t is not None]
    if known:
        total = sum(known)
        what = "at most" if all(r.bounded for r in runs) else "estimated"
        partial = "" if len(known) == len(runs) else f" for {len(known)} of them"
        if all(r.steps is None for r in runs):
            partial += " (their timeouts)"
        parallel = f" ({jobs} at a time: {duration(total / jobs)} of wall time)" if jobs > 1 else ""
        est = f"; {what} {duration(total)} of solver time{partial}{parallel}"
    else:
        est = "; time not estimated (the steps are known only when the runs end)"
    over = " (--force: above the limit)" if big is not None and (big.cells or 0) > limit else ""
    runs_word = "run" if len(runs) == 1 else "runs"
    print_line(f"{command}: {len(runs)} {runs_word} of {span}{est}{over}", flush=True)


def _show(x: Any) -> str:
    return f"{x:g}" if isinstance(x, float) else str(x)


def unique(option: str, values: Sequence[T], name: Callable[[T], Hashable] = lambda v: v) -> list[T]:
    """``values`` unchanged, or a one-line refusal naming a value given twice (or two values that
    make the same run, ``name(value)``: the run's folder)."""
    seen: dict[Hashable, T] = {}
    given = " ".join(_show(x) for x in values)
    for v in values:
        key = name(v)
        if key in seen:
            first = seen[key]
            if first == v:
                raise CommandError(f"{option} {given}: {_show(v)} is given twice; each value is one run: give it once")
            raise CommandError(
                f"{option} {given}: {_show(first)} and {_show(v)} make the same run ({key}); give values that differ"
            )
        seen[key] = v
    return list(values)


def _resolve(value: Any, entries: dict[str, Any]) -> int | None:
    if isinstance(value, bool):
        return None
    if isinstance(value, int):
        return value
    if isinstance(value, float) and value.is_integer():
        return int(value)
    if isinstance(value, str) and value.startswith("$"):
        return _resolve(entries.get(value[1:]), entries)
    return None


def block_cells(case: str | os.PathLike[str]) -> int | None:
    """Cells of ``system/blockMeshDict`` (hex blocks, counts literal or ``$name`` of the same
    dictionary), or None when they cannot be told before the case's own preparation."""
    from ektfoam.cases.read import dictionary

    path = Path(case) / "system" / "blockMeshDict"
    try:
        d = dictionary(path)
    except Exception:
        return None
    blocks = d.get("blocks")
    if not isinstance(blocks, (list, tuple)):
        return None
    total, found = 0, False
    items = list(blocks)
    for k, item in enumerate(items):
        if item == "hex" and k + 2 < len(items) and isinstance(items[k + 2], (list, tuple)):
            counts = [_resolve(c, d) for c in items[k + 2]]
            if len(counts) != 3 or any(c is None or c < 1 for c in counts):
                return None
            total += math.prod(c for c in counts if c is not None)
            found = True
    return total if found else None


def collapse_cells(case: str | os.PathLike[str], aspect: float | None = None, cells: int | None = None) -> int:
    """Cells of a column-collapse case (``constant/columnParameters``: planar or axisymmetric) at
    aspect ratio ``aspect`` and ``cells`` across the column: the count its Allrun's mesh will have
    (``nx = int(L0 (1 + domainLength a)/dx + 0.999)``, ``ny = int(H0 (1 + airHeight)/dx + 0.999)``)."""
    from ektfoam.cases.read import as_float, dictionary

    path = Path(case) / "constant" / "columnParameters"
    p = dictionary(path)
    length = as_float(p["R0"] if "R0" in p else p["L0"], f"{path}: L0")
    a = as_float(p["aspectRatio"], f"{path}: aspectRatio") if aspect is None else aspect
    n = int(as_float(p["cells"], f"{path}: cells")) if cells is None else cells
    fx = as_float(p["domainLength"], f"{path}: domainLength")
    fy = as_float(p["airHeight"], f"{path}: airHeight")
    H0 = a * length
    dx = min(length, H0) / n
    nx = int(length * (1 + fx * a) / dx + 0.999)
    ny = int(H0 * (1 + fy) / dx + 0.999)
    return nx * ny


def collapse_steps(aspect: float, cells: int) -> int:
    """Estimated time steps of a column collapse to 24 sqrt(H0/g) (the tutorials' end time).

    Measured with the tutorial's projection at a = 1: 2476, 4147, 6045 steps at 16, 32, 64 cells
    across (docs/rest.md: like cells^0.7); a Courant step makes them grow with H0/dx, i.e. like
    ``a`` above a = 1 (a = 2: 1.8 to 1.9 times a = 1).
    """
    return int(2476 * (cells / 16) ** 0.7 * max(aspect, 1.0))
