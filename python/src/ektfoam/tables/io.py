"""Table files: OpenFOAM dictionaries (readable by IOdictionary, foamlib and the C++ model).

Writing formats floats with ``repr`` (shortest text that round-trips exactly), so the C++
reader sees the very numbers Python evaluates. Files are written to a temporary name and
renamed: a failed write never leaves a half-written table behind.
"""

from __future__ import annotations

import math
import os
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np

from .. import checks
from ..outputs import staged_file
from .table import FORMAT_REVISION, INTERPOLATION, Segment, Table, TableError

_BANNER = """\
/*--------------------------------*- C++ -*----------------------------------*\\
| ektFoam lookup table: mu(I) and alpha(I), cubic Hermite in ln I            |
| (docs/tables.md). Written by `ektfoam table`; edits are detected: the       |
| model checks the revision, the header and the data when it loads a table.   |
\\*---------------------------------------------------------------------------*/
FoamFile
{
    version     2.0;
    format      ascii;
    class       dictionary;
    object      %s;
}
"""


def _num(x: float) -> str:
    x = float(x)
    if not math.isfinite(x):
        raise TableError(f"refusing to write the non-finite value {x}")
    return repr(x)


def _list(v) -> str:
    body = "\n".join(" ".join(_num(x) for x in v[i : i + 4]) for i in range(0, len(v), 4))
    return f"{len(v)}\n(\n{body}\n)"


def render(table: Table, object_name: str = "ektTable") -> str:
    """The table file's text."""
    h = table.header
    lines = [_BANNER % object_name, ""]
    kv = [
        ("formatRevision", str(FORMAT_REVISION)),
        ("generator", f'"{h.get("generator", "ektfoam")}"'),
        ("law", str(h.get("law", "EKT"))),
    ]
    for key in ("e_n", "mu_p", "nu_s"):
        if key in h:
            kv.append((key, _num(h[key])))
    if h.get("source"):
        kv.append(("source", f'"{h["source"]}"'))
    kv += [
        ("tolerance", _num(h["tolerance"])),
        ("interpolation", INTERPOLATION),
        ("belowRange", table.below),
        ("aboveRange", table.above),
        ("I_min", _num(table.I_min)),
        ("I_max", _num(table.I_max)),
        ("nNodes", str(table.n_nodes)),
        ("mu_s", _num(table.mu_s)),
        ("alpha_s", _num(table.alpha_s)),
        ("hasAlpha", "true" if h.get("hasAlpha", True) else "false"),
    ]
    for k, v in kv:
        lines.append(f"{k:<16}{v};")
    err = h.get("certifiedError")
    if err:
        lines.append(
            f"certifiedError  {{ mu {_num(err['mu'])}; alpha {_num(err['alpha'])}; "
            f"checkPoints {int(err['checkPoints'])}; }}"
        )
    lines.append(f"nSegments       {len(table.segments)};")
    for i, seg in enumerate(table.segments):
        lines += ["", f"segment{i}", "{", f"    sStart  {_num(seg.s0)};", f"    sEnd    {_num(seg.s1)};"]
        for name in ("mu", "dmu", "alpha", "dalpha"):
            lines.append(f"    {name}\n{_list(getattr(seg, name))};")
        lines.append("}")
    lines.append("")
    lines.append("// " + "*" * 73 + " //")
    return "\n".join(lines) + "\n"


def write_table(table: Table, path: str | os.PathLike[str]) -> None:
    """Write ``table`` to ``path`` atomically (temporary file, then rename)."""
    checks.kind("table", table, Table, "a Table, as build_ekt_table or build_user_table return it")
    checks.kind("path", path, (str, os.PathLike), "a file path (str or os.PathLike)")
    path = Path(path)
    text = render(table, object_name=path.name)
    with staged_file(path) as tmp:  # an OS error names path, not the temporary
        tmp.write_text(text)


def _get(d: Mapping, key: str, path: Path):
    if key not in d:
        raise TableError(f"{path}: keyword '{key}' is missing")
    return d[key]


def _float(d: Mapping, key: str, path: Path) -> float:
    v = _get(d, key, path)
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        raise TableError(f"{path}: '{key}' must be a number, got {v!r}")
    if not math.isfinite(float(v)):
        raise TableError(f"{path}: '{key}' = {v} is not finite")
    return float(v)


def read_table(path: str | os.PathLike[str], *, expect: Mapping[str, float] | None = None) -> Table:
    """Read and check a table file.

    Parameters
    ----------
    path : path
        The table file.
    expect : mapping, optional
        Material parameters the table must have been made for (e.g. ``{"e_n": 0.7,
        "mu_p": 0.5}``); a mismatch raises :class:`TableError` naming both values.
    """
    from foamlib import FoamFile

    checks.kind("path", path, (str, os.PathLike), "a file path (str or os.PathLike)")
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"{path}: no such table file")
    try:
        d: Any = FoamFile(path).as_dict()  # entries typed at run time, by _get/_float
    except Exception as exc:  # foamlib's parse errors: the file is not a dictionary
        raise TableError(f"{path}: not a readable OpenFOAM dictionary ({exc})") from exc
    rev = _get(d, "formatRevision", path)
    if rev != FORMAT_REVISION:
        raise TableError(f"{path}: formatRevision {rev!r}, this ektfoam reads revision {FORMAT_REVISION}")
    interp = _get(d, "interpolation", path)
    if interp != INTERPOLATION:
        raise TableError(f"{path}: interpolation '{interp}' is not '{INTERPOLATION}'")
    header: dict = {
        "law": _get(d, "law", path),
        "generator": d.get("generator", ""),
        "tolerance": _float(d, "tolerance", path),
        "hasAlpha": bool(d.get("hasAlpha", True)),
    }
    for key in ("e_n", "mu_p", "nu_s"):
        if key in d:
            header[key] = _float(d, key, path)
    if "source" in d:
        header["source"] = d["source"]
    if "certifiedError" in d:
        header["certifiedError"] = dict(d["certifiedError"])
    for key, want in (expect or {}).items():
        have = header.get(key)
        if have is None or have != float(want):
            raise TableError(f"{path}: table made for {key} = {have}, the case has {key} = {want}")
    n_seg = _get(d, "nSegments", path)
    if not isinstance(n_seg, int) or n_seg < 1:
        raise TableError(f"{path}: nSegments = {n_seg!r} must be an integer >= 1")
    segs = []
    for k in range(n_seg):
        sd = _get(d, f"segment{k}", path)
        arrays = {}
        for name in ("mu", "dmu", "alpha", "dalpha"):
            v = _get(sd, name, path)
            try:
                arr = np.asarray(v, dtype=float)
            except (TypeError, ValueError):
                arr = None
            if arr is None or arr.ndim != 1:
                # foamlib keeps "N ( ... )" as [N, [...]] when the count and the items disagree
                raise TableError(
                    f"{path}: segment{k} {name} is not a list of numbers "
                    "(its size and its items disagree: truncated or edited?)"
                )
            arrays[name] = arr
        segs.append(Segment(_float(sd, "sStart", path), _float(sd, "sEnd", path), **arrays))
    try:
        table = Table(
            segs,
            _float(d, "mu_s", path),
            _float(d, "alpha_s", path),
            header,
            below=_get(d, "belowRange", path),
            above=_get(d, "aboveRange", path),
        )
    except TableError as exc:
        raise TableError(f"{path}: {exc}") from None
    n_nodes = _get(d, "nNodes", path)
    if n_nodes != table.n_nodes:
        raise TableError(f"{path}: nNodes = {n_nodes} but the segments hold {table.n_nodes} nodes (truncated?)")
    for key, have in (("I_min", table.I_min), ("I_max", table.I_max)):
        if not math.isclose(_float(d, key, path), have, rel_tol=1e-12):
            raise TableError(f"{path}: {key} = {d[key]} does not match the axis ({have!r})")
    return table
