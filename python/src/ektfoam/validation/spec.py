"""Read a case's validation spec, ``system/ektValidation`` (an OpenFOAM dictionary)."""
from __future__ import annotations

from pathlib import Path
from typing import Any

#: kind keyword in system/ektValidation -> module under ektfoam.validation
KINDS: dict[str, str] = {
    "planeShear": "ektfoam.validation.plane_shear",
    "inclinedPlane": "ektfoam.validation.inclined_plane",
    "columnCollapse": "ektfoam.validation.column_collapse",
    "nonLocalIncline": "ektfoam.validation.nonlocal_incline",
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
        raise FileNotFoundError(
            f"{path}: no validation spec (a dictionary with 'kind' one of {sorted(KINDS)})"
        )
    spec = dict(FoamFile(path).as_dict())
    spec.pop("FoamFile", None)
    kind = spec.get("kind")
    if kind not in KINDS:
        raise ValueError(f"{path}: kind {kind!r} is not one of {sorted(KINDS)}")
    return spec
