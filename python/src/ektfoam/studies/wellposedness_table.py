"""``ektfoam wellposedness-table``: the table of ill-posed bounds and regularisation constants
of ``docs/wellposedness.md`` (one row per interparticle friction), as Markdown on stdout.
"""

from __future__ import annotations

import argparse

from ektfoam.wellposedness import bounds_table

__all__ = ["MU_P_VALUES", "markdown", "add_arguments", "run"]

#: the interparticle frictions of the docs table
MU_P_VALUES = (0.0, 0.05, 0.1, 0.2, 0.3, 0.5, 0.75, 1.0, 2.0, 3.0)


def markdown(rows: list[dict[str, float]]) -> str:
    head = (
        "| mu_p | nu_s | mu_s | I_N: ill-posed below | I_freeze: ill-posed above | I_join | mu(I_join) "
        "| A | mu_reg < mu_s below I = | mu_reg(1e-6) |"
    )
    lines = [head, "|" + "---|" * 10]
    for r in rows:
        lines.append(
            f"| {r['mu_p']:g} | {r['nu_s']:.4f} | {r['mu_s']:.4f} | {r['I_neutral']:.6e} | {r['I_freeze']:.6f} | "
            f"{r['I_join']:.6e} | {r['mu_join']:.5f} | {r['A']:.4e} | {r['I_below_mu_s']:.3e} | "
            f"{r['mu_reg_1e-6']:.4f} |"
        )
    return "\n".join(lines)


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--e-n", type=float, default=0.7, help="normal restitution e_n, in (0, 1] [-] (default 0.7)")


def run(args: argparse.Namespace) -> int:
    print(markdown(bounds_table(args.e_n, MU_P_VALUES)))
    return 0
