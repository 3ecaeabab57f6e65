"""The ``ektfoam`` command line: one entry point, one module per sub-command.

Each sub-command lives in its own module exposing ``add_arguments(parser)`` and
``run(args) -> int``; modules are imported only when their command runs, so
``ektfoam --help`` stays fast and a broken optional dependency affects only its
own command.
"""

from __future__ import annotations

import argparse
import importlib
import importlib.util
import sys

from .errors import CommandError

#: sub-command -> (module, one-line help)
COMMANDS: dict[str, tuple[str, str]] = {
    "figures": ("ektfoam.figures", "PNG figures of the seed theory's curves (Figs. 2-8)"),
    "table": ("ektfoam.tables.command", "write a certified mu(I), nu(I) lookup table for the C++ model"),
    "validate": ("ektfoam.validation.command", "validate a finished tutorial case against theory"),
    "sweep": ("ektfoam.studies.sweep", "numerical rheometer: run a plane-shear case at many wall speeds"),
    "collapse-sweep": (
        "ektfoam.studies.collapse_sweep",
        "granular column collapse at several aspect ratios vs Lube/Lajeunesse",
    ),
    "advise": ("ektfoam.advise", "report the I range a case visits and the cheapest adequate law"),
    "bench": ("ektfoam.studies.bench", "whole-case speed/accuracy trade study"),
    "table-study": ("ektfoam.studies.table_sizes", "table node count and memory versus certified error (docs)"),
    "extremes": ("ektfoam.studies.extremes", "solver runs at the extremes: run matrix, table and figure (docs)"),
    "wellposedness-experiment": (
        "ektfoam.studies.wellposedness.command",
        "perturbation growth under mesh refinement (set up, perturb, analyse, run)",
    ),
    "wellposedness-table": (
        "ektfoam.studies.wellposedness_table",
        "Markdown table of the ill-posed bounds and Barker-Gray constants (docs)",
    ),
    "nonlocal-incline": (
        "ektfoam.non_local.cli.incline",
        "steady layer on an incline from non-local EKT (profile.json + PNG)",
    ),
    "hstop": ("ektfoam.non_local.cli.hstop", "stopping height h_stop(theta) of non-local EKT"),
    "nonlocal-study": (
        "ektfoam.studies.non_local",
        "non-local EKT studies: h_stop(theta), flow rule, profiles, base map (docs figures)",
    ),
}


def _available() -> dict[str, tuple[str, str]]:
    found = {}
    for name, (module, text) in COMMANDS.items():
        if importlib.util.find_spec(module.rsplit(".", 1)[0]) is None:
            continue
        try:
            if importlib.util.find_spec(module) is None:
                continue
        except ModuleNotFoundError:
            continue
        found[name] = (module, text)
    return found


def build_parser(commands: dict[str, tuple[str, str]] | None = None) -> argparse.ArgumentParser:
    from . import __version__

    commands = _available() if commands is None else commands
    parser = argparse.ArgumentParser(
        prog="ektfoam",
        description="Extended kinetic theory mu(I) rheology for OpenFOAM (Berzi & Vescovi 2015).",
    )
    parser.add_argument("--version", action="version", version=f"ektfoam {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name, (module, text) in commands.items():
        p = sub.add_parser(name, help=text, description=text)
        p.set_defaults(_module=module)
        importlib.import_module(module).add_arguments(p)
    return parser


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    commands = _available()
    # Import only the module of the command asked for (fast --help for the others).
    wanted = next((a for a in argv if not a.startswith("-")), None)
    parser = build_parser({wanted: commands[wanted]}) if wanted in commands else build_parser(commands)
    args = parser.parse_args(argv)
    if args.command is None:
        parser.print_help()
        return 2
    try:
        return int(importlib.import_module(args._module).run(args) or 0)
    except (CommandError, ValueError, FileNotFoundError) as exc:
        print(f"ektfoam {args.command}: error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
