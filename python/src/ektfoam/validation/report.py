"""The validation result: one row per checked quantity, printed as a table."""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass


@dataclass(frozen=True)
class Check:
    """One validated quantity.

    ``error`` is what is compared with ``tolerance`` (relative unless ``unit`` says
    otherwise); a check passes when ``error <= tolerance`` and the error is finite.
    """

    quantity: str
    simulated: float
    reference: float
    error: float
    tolerance: float
    unit: str = ""
    note: str = ""

    @property
    def passed(self) -> bool:
        return math.isfinite(self.error) and self.error <= self.tolerance


def _fmt(x: float) -> str:
    if isinstance(x, str):
        return x
    if x == 0 or (1e-3 <= abs(x) < 1e5):
        return f"{x:.5g}"
    return f"{x:.3e}"


def format_table(checks: Sequence[Check], title: str = "") -> str:
    """The checks as a fixed-width text table (quantity, simulated, reference, error, tolerance, pass)."""
    head = ("quantity", "simulated", "reference", "error", "tolerance", "pass")
    rows = [
        (
            c.quantity + (f" [{c.unit}]" if c.unit else ""),
            _fmt(c.simulated),
            _fmt(c.reference),
            _fmt(c.error),
            _fmt(c.tolerance),
            "PASS" if c.passed else "FAIL",
        )
        for c in checks
    ]
    widths = [max(len(r[i]) for r in (head, *rows)) for i in range(len(head))]
    line = "  ".join("-" * w for w in widths)
    out = [title] if title else []
    out += ["  ".join(h.ljust(w) for h, w in zip(head, widths)), line]
    out += ["  ".join(v.ljust(w) for v, w in zip(r, widths)) for r in rows]
    notes = [f"  {c.quantity}: {c.note}" for c in checks if c.note]
    if notes:
        out += ["notes:", *notes]
    return "\n".join(out)


def all_passed(checks: Sequence[Check]) -> bool:
    return bool(checks) and all(c.passed for c in checks)
