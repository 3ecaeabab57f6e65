"""``ektfoam validate CASE``: validate a finished case against its reference.

Prints the table of checks, writes PNG plots into ``CASE/validation/`` (or ``--output``),
and exits 1 when a check fails (2 on bad input).
"""

from __future__ import annotations

import argparse
import importlib
import json
from pathlib import Path

from .report import all_passed, format_table
from .spec import KINDS, read_spec


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("case", type=Path, help="finished OpenFOAM case with system/ektValidation")
    parser.add_argument(
        "--output", type=Path, default=None, help="folder for plots and results.json (default CASE/validation)"
    )


def resolve_outputs(args: argparse.Namespace) -> None:
    """Make the default ``--output`` (CASE/validation) explicit before the work starts.

    The entry point then checks it up front like a given one and, when the command fails,
    removes it if this run created it (issue 25: a failed validate left an empty validation/).
    """
    if args.output is None:
        args.output = Path(args.case) / "validation"


def validate_case(case: Path, outdir: Path | None = None):
    """Run the validation of ``case``; returns (spec, checks)."""
    case = Path(case)
    if not case.is_dir():
        raise FileNotFoundError(f"{case}: no such case folder")
    spec = read_spec(case)
    outdir = Path(outdir) if outdir is not None else case / "validation"
    outdir.mkdir(parents=True, exist_ok=True)
    module = importlib.import_module(KINDS[spec["kind"]])
    checks = module.validate(case, spec, outdir)
    (outdir / "results.json").write_text(
        json.dumps([dict(c.__dict__, passed=c.passed) for c in checks], indent=1, default=float)
    )
    return spec, checks


def run(args: argparse.Namespace) -> int:
    spec, checks = validate_case(args.case, args.output)
    print(format_table(checks, title=f"ektfoam validate {args.case} ({spec['kind']})"))
    return 0 if all_passed(checks) else 1
