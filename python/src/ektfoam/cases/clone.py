"""Clone a case and edit its files (foamlib), never touching the source case."""

from __future__ import annotations

import contextlib
import io
import os
import shutil
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from ..outputs import clear_for, mark

__all__ = ["clone_case", "restore_0", "set_entries", "set_patch_value", "set_internal_field"]

#: the owner named in the marker of a clone: any later clone_case may replace it
CLONE_OWNER = "clone"


def clone_case(src: str | os.PathLike[str], dst: str | os.PathLike[str], *, overwrite: bool = False) -> Path:
    """A clean copy of case ``src`` at ``dst`` (foamlib ``FoamCase.clone``: copy, then Allclean).

    Parameters
    ----------
    src, dst : path
        Source case (left untouched) and destination folder.
    overwrite : bool
        Replace an existing ``dst``; without it an existing ``dst`` is an error. Only an earlier
        clone (marked by this function, :func:`ektfoam.outputs.mark`) or an empty folder is
        replaced: any other folder, one that contains ``src`` or lies inside it, is refused
        (:class:`ektfoam.outputs.OutputRefused`), and nothing is removed.
    """
    from foamlib import FoamCase

    src, dst = Path(src).resolve(), Path(dst).resolve()
    if not (src / "system" / "controlDict").is_file():
        raise FileNotFoundError(f"{src}: not an OpenFOAM case (no system/controlDict)")
    if dst == src or src in dst.parents:
        raise ValueError(f"clone destination {dst} must lie outside the source case {src}")
    if dst.exists() and not overwrite:
        raise FileExistsError(f"{dst} exists (remove it or pass overwrite)")
    clear_for(dst, CLONE_OWNER, inputs=[src])
    dst.parent.mkdir(parents=True, exist_ok=True)
    # foamlib reports its Allclean run on stdout (a rich progress line): keep the caller's
    # output (a progress bar, a table) clean.
    with contextlib.redirect_stdout(io.StringIO()):
        FoamCase(src).clone(dst)
    mark(dst, CLONE_OWNER)
    return dst


def restore_0(case: str | os.PathLike[str]) -> Path:
    """Copy ``0.orig`` to ``0`` (as RunFunctions' ``restore0Dir``)."""
    case = Path(case)
    orig, zero = case / "0.orig", case / "0"
    if not orig.is_dir():
        raise FileNotFoundError(f"{orig}: no initial-condition folder 0.orig")
    if zero.exists():
        shutil.rmtree(zero)
    shutil.copytree(orig, zero)
    return zero


def set_entries(path: str | os.PathLike[str], entries: Mapping[str, Any]) -> None:
    """Set top-level or nested (``"PIMPLE/pRefValue"``) entries of a dictionary file."""
    from foamlib import FoamFile

    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"{path}: no such dictionary")
    f: Any = FoamFile(path)  # entries typed at run time
    with f:  # one write for all edits
        for key, value in entries.items():
            first, *rest = key.split("/")
            if rest:
                nested = (first, *rest)
                f[nested] = value
            else:
                f[first] = value


def set_patch_value(path: str | os.PathLike[str], patch: str, value: Sequence[float] | float) -> None:
    """Set the ``value`` of one patch of a field file (``uniform`` value)."""
    from foamlib import FoamFieldFile

    path = Path(path)
    f = FoamFieldFile(path)
    if patch not in f.boundary_field:
        raise KeyError(f"{path}: no patch {patch!r} in boundaryField (has {sorted(f.boundary_field)})")
    bf: Any = f.boundary_field  # patch sub-dictionaries, typed at run time
    bf[patch]["value"] = value


def set_internal_field(path: str | os.PathLike[str], values: np.ndarray) -> None:
    """Set the internal field of a field file to per-cell values (``nonuniform List<...>``)."""
    from foamlib import FoamFieldFile

    FoamFieldFile(Path(path)).internal_field = np.asarray(values, float)
