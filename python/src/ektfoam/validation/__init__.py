"""Validation of tutorial results against theory, analytic solutions and experiments.

One module per case kind (``plane_shear``, ``inclined_plane``, ``column_collapse``, ...), each
exposing ``validate(case, spec, outdir) -> list[Check]``. A case names its kind in
``system/ektValidation`` (an OpenFOAM dictionary: ``kind planeShear;`` plus optional
tolerances), read by :func:`ektfoam.validation.spec.read_spec`.
"""

from .report import Check, all_passed, format_table

__all__ = ["Check", "format_table", "all_passed"]
