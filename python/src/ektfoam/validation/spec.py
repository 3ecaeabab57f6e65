"""Read a case's validation spec, ``system/ektValidation`` (an OpenFOAM dictionary)."""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any

#: kind keyword in system/ektValidation -> module under ektfoam.validation
KINDS: dict[str, str] = {
    "planeShear": "ektfoam.validation.plane_shear",
    "inclinedPlane": "ektfoam.validation.inclined_plane",
    "columnCollapse": "ektfoam.validation.column_collapse",
}


def read_spec(case: str | Path) -> dict[str, Any]:
    """The case's validation spec as a plain dict (``kind`` always present).

    Raises
    ------
    FileNotFoundError
        The case or its ``system/ektValidation`` is missing.
    ValueError
        ``kind`` is missing or unknown.
    """
    from foamlib import FoamFile

    case = Path(case)
    path = case / "system" / "ektValidation"
    if not path.is_file():
        raise FileNotFoundError(f"{path}: no validation spec (a dictionary with 'kind' one of {sorted(KINDS)})")
    spec: dict[str, Any] = {str(k): v for k, v in FoamFile(path).as_dict().items()}
    spec.pop("FoamFile", None)
    kind = spec.get("kind")
    if kind not in KINDS:
        raise ValueError(f"{path}: kind {kind!r} is not one of {sorted(KINDS)}")
    return spec


def tolerances(spec: Mapping[str, Any], defaults: Mapping[str, float]) -> dict[str, float]:
    """The tolerances of a validation: ``defaults``, each overridden by the spec's entry of that name.

    Raises
    ------
    ValueError
        An entry that is not a number, or not > 0.
    """
    from ..cases.read import as_float

    out = dict(defaults)
    for key in defaults:
        if key in spec:
            out[key] = as_float(spec[key], f"system/ektValidation: {key}")
            if not out[key] > 0:
                raise ValueError(f"system/ektValidation: {key} = {out[key]:g} must be > 0")
    return out
