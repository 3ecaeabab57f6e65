"""``ektfoam table``: write a certified lookup table or convert a user's curve.

The table-size study is ``ektfoam table-study`` (:mod:`ektfoam.studies.table_sizes`).

Examples
--------
ektfoam table --e-n 0.7 --mu-p 0.5 --tolerance 1e-8 --output constant/ektTable
ektfoam table --csv dem.csv --tolerance 1e-4 --output constant/ektTable
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.formatter_class = argparse.RawDescriptionHelpFormatter
    parser.epilog = __doc__.split("Examples\n--------\n", 1)[1]
    parser.add_argument("--e-n", type=float, help="normal restitution e_n, in (0, 1] [-]")
    parser.add_argument("--mu-p", type=float, help="interparticle friction mu_p, >= 0 [-]")
    parser.add_argument(
        "--tolerance",
        type=float,
        default=1e-8,
        help="max relative error of mu and alpha, in [1e-13, 1e-2] (default 1e-8)",
    )
    parser.add_argument("--I-min", type=float, default=None, help="lowest tabulated I [-] (default 1e-8)")
    parser.add_argument("--I-max", type=float, default=None, help="highest tabulated I [-] (default 10)")
    parser.add_argument(
        "--below",
        choices=("asymptote", "clamp"),
        default=None,
        help="below I_min: the theory's I^2 approach to (mu_s, nu_s), or hold (default asymptote)",
    )
    parser.add_argument(
        "--csv", type=Path, help="convert a user's curve: CSV with columns I, mu[, phi] (header line optional)"
    )
    parser.add_argument("--output", type=Path, help="table file to write (e.g. constant/ektTable)")


def _read_csv(path: Path):
    if not path.is_file():
        raise FileNotFoundError(f"{path}: no such CSV file")
    try:
        data = np.genfromtxt(path, delimiter=",", comments="#", names=None, dtype=float)
    except ValueError as exc:
        raise ValueError(f"{path}: not a numeric CSV table of I, mu[, phi] ({exc})") from None
    if data.ndim == 2 and np.all(np.isnan(data[0])):  # a header line
        data = data[1:]
    if data.ndim != 2 or data.shape[1] not in (2, 3):
        raise ValueError(f"{path}: expected 2 or 3 columns (I, mu[, phi]), got shape {data.shape}")
    return data[:, 0], data[:, 1], (data[:, 2] if data.shape[1] == 3 else None)


def run(args: argparse.Namespace) -> int:
    from .build import build_ekt_table, build_user_table
    from .io import write_table

    if args.output is None:
        raise ValueError("--output is required (the table file to write, e.g. constant/ektTable)")
    if args.output.is_dir():
        raise ValueError(f"--output {args.output}: is a folder; name the table file, e.g. {args.output / 'ektTable'}")
    if args.csv is not None:
        if args.e_n is not None or args.mu_p is not None:
            raise ValueError("--csv takes the curve from the file: do not give --e-n/--mu-p")
        ignored = [
            opt
            for opt, v in (("--I-min", args.I_min), ("--I-max", args.I_max), ("--below", args.below))
            if v is not None
        ]
        if ignored:
            raise ValueError(
                f"--csv takes the I range from the file and holds its end values: {'/'.join(ignored)} "
                "would be ignored; remove it (or trim the CSV)"
            )
        I, mu, phi = _read_csv(args.csv)
        table = build_user_table(I, mu, phi, tolerance=args.tolerance, source=str(args.csv))
    else:
        from ..model import EKT

        if args.e_n is None or args.mu_p is None:
            raise ValueError("--e-n and --mu-p are required (or --csv for a user's curve)")
        I_min = 1e-8 if args.I_min is None else args.I_min
        I_max = 10.0 if args.I_max is None else args.I_max
        below = args.below or "asymptote"
        table = build_ekt_table(EKT(args.e_n, args.mu_p), args.tolerance, I_min, I_max, below=below)
    write_table(table, args.output)
    err = table.header["certifiedError"]
    print(
        f"wrote {args.output}: law {table.header['law']}, I in [{table.I_min:g}, {table.I_max:g}], "
        f"{table.n_nodes} nodes in {len(table.segments)} segments, {table.nbytes / 1024:.1f} kB"
    )
    print(
        f"certified max relative error: mu {err['mu']:.2e}, alpha {err['alpha']:.2e} "
        f"on {err['checkPoints']} check points (tolerance {args.tolerance:g})"
    )
    return 0
