"""Validation of the ``columnCollapse3D`` tutorial: final deposit of an axisymmetric column.

A cylinder of grains of radius ``R0`` and height ``H0 = a R0`` collapses on a rough bed under
air, computed on a one-cell wedge (``columnGeometry axisymmetric`` in ``constant/column``).
The reading, the deposit thickness ``h(r) = sum_y alpha dy``, the front (where ``h`` first
falls below ``frontGrains`` grain diameters walking out from the axis; the tutorial: one grain,
:func:`~ektfoam.validation.column_collapse.front_threshold`) and the band check are those of
the planar collapse (:mod:`ektfoam.validation.column_collapse`); what changes is the measure of the bed,
``2 pi r dr`` instead of ``dx`` (:meth:`~ektfoam.validation.column_collapse.Deposit.measure`),
and the experimental fits.

References (axisymmetric experiments; see docs/columnCollapse3D.md for their provenance,
which is second-hand: the papers themselves could not be read here):

- Lube, Huppert, Sparks & Hallworth 2004, J. Fluid Mech. 508, 175 (sand, salt, couscous,
  rice, sugar), abstract as quoted verbatim by other public documents:
  ``(L - R0)/R0 = 1.24 a`` for ``a < 1.7`` and ``1.6 a^(1/2)`` above; final height
  ``H/R0 = 0.88 a^(1/6)`` for large ``a`` (prefactor as restated second-hand) and ``H = H0``
  (the summit untouched) for small ``a``: used as ``min(a, 0.88 a^(1/6))``, continuous at
  ``a = 0.88^1.2 = 0.858``.
- Lajeunesse, Mangeney-Castelnau & Vilotte 2004, Phys. Fluids 16, 2371 (glass beads), as
  quoted by Staron & Hinch 2005 (arXiv physics/0501022, section III) in the restatements
  reached: ``(L - R0)/R0 = 1.0 a`` for ``a < 0.74`` and ``2.0 a^(1/2)`` above (the quote
  jumps at 0.74); ``H/R0 = a`` for ``a < 0.74`` and a plateau ``0.74`` above.

Checks (tolerances from ``system/ektValidation``):

==============  ==============================================================================
``runoutBand``  ``(L - R0)/R0`` inside ``[(1 - b) min, (1 + b) max]`` of the two runout fits
``heightBand``  ``H/R0`` inside ``[(1 - b) min, (1 + b) max]`` of the two height fits
``arrest``      volume fraction of the deposit displaced over the last 20 % of the run,
                ``sum |h(t_end) - h(t_0.8)| 2 pi r dr / sum h 2 pi r dr``
``mass``        relative change of the granular volume: the solver's (log
                ``volIntegrate(alpha)`` against the wedge's ``tan(w/2) R0^2 H0``) and the
                deposit's ``sum h 2 pi r dr`` against ``pi R0^2 H0``
(domain)        the front stays two cells away from the outer wall
==============  ==============================================================================
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

from . import column_collapse as cc
from .report import Check
from .spec import tolerances

__all__ = [
    "runout_lube2004",
    "runout_lajeunesse2004",
    "height_lube2004",
    "height_lajeunesse2004",
    "RUNOUT_FITS",
    "HEIGHT_FITS",
    "COMPARISON_FITS",
    "wedge_volume",
    "validate",
]

#: default tolerances (``system/ektValidation`` overrides)
DEFAULTS: dict[str, float] = {**cc.DEFAULTS, "runoutBand": 0.25, "heightBand": 0.4, "arrest": 0.02, "mass": 0.01}


def runout_lube2004(a: float) -> float:
    """Lube et al. 2004 (axisymmetric): ``(L - R0)/R0 = 1.24 a`` (a < 1.7), ``1.6 a^(1/2)`` (a >= 1.7).

    >>> runout_lube2004(1.0), runout_lube2004(4.0)
    (1.24, 3.2)
    """
    a = cc._check_a(a)
    return 1.24 * a if a < 1.7 else 1.6 * math.sqrt(a)


def runout_lajeunesse2004(a: float) -> float:
    """Lajeunesse et al. 2004 as quoted by Staron & Hinch 2005: ``1.0 a`` (a < 0.74), ``2.0 a^(1/2)``.

    >>> runout_lajeunesse2004(0.5), runout_lajeunesse2004(4.0)
    (0.5, 4.0)
    """
    a = cc._check_a(a)
    return a if a < 0.74 else 2.0 * math.sqrt(a)


def height_lube2004(a: float) -> float:
    """Lube et al. 2004 final height: ``H/R0 = min(a, 0.88 a^(1/6))`` (the summit untouched for small a).

    >>> height_lube2004(0.5), round(height_lube2004(64.0), 12)
    (0.5, 1.76)
    """
    a = cc._check_a(a)
    return min(a, 0.88 * a ** (1.0 / 6.0))


def height_lajeunesse2004(a: float) -> float:
    """Lajeunesse et al. 2004 final height: ``H/R0 = a`` (a < 0.74), a plateau of 0.74 above.

    >>> height_lajeunesse2004(0.5), height_lajeunesse2004(3.0)
    (0.5, 0.74)
    """
    return min(cc._check_a(a), 0.74)


RUNOUT_FITS = (cc.Fit("Lube 2004", runout_lube2004), cc.Fit("Lajeunesse 2004", runout_lajeunesse2004))
HEIGHT_FITS = (cc.Fit("Lube 2004", height_lube2004), cc.Fit("Lajeunesse 2004", height_lajeunesse2004))
#: no axisymmetric continuum result with a fit was reached: nothing to compare with
COMPARISON_FITS: tuple[cc.Fit, ...] = ()


def wedge_volume(col: cc.Column) -> float:
    """Volume of the initial column in the wedge mesh, ``tan(w/2) R0^2 H0`` [m3].

    The wedge's planar faces sit at ``z = +-r tan(w/2)``: a ring of cells between ``r1`` and
    ``r2`` holds ``tan(w/2) (r2^2 - r1^2)`` per unit height (checkMesh's total volume
    ``tan(w/2) Lx^2 Ly`` is the same formula). Exact when ``R0`` and ``H0`` fall on cell faces,
    as they do for the tutorial's ``cells / min(1, a)`` integer.
    """
    if not (0 < col.wedge_angle <= 10):
        raise ValueError(f"{col.case}: wedgeAngle {col.wedge_angle:g} deg must lie in (0, 10]")
    return math.tan(math.radians(0.5 * col.wedge_angle)) * col.L0**2 * col.H0


def validate(case: Path, spec: dict[str, Any], outdir: Path) -> list[Check]:
    """Deposit of the latest time against the axisymmetric fits; plots into ``outdir``."""
    tol = tolerances(spec, DEFAULTS)
    dep = cc.analyse(case)
    col = dep.column
    if col.geometry != "axisymmetric":
        raise ValueError(f"{case}: constant/column is {col.geometry}; validate it with kind columnCollapse")
    checks = [
        cc.band_check(
            "runout (L - R0)/R0",
            col.a,
            dep.runout,
            RUNOUT_FITS,
            tol["runoutBand"],
            extra=f"front where h(r) first falls below {dep.h_front:.3g} m = {dep.h_front / col.dx:.2g} cell",
        ),
        cc.band_check(
            "deposit height H/R0",
            col.a,
            dep.final_height,
            HEIGHT_FITS,
            tol["heightBand"],
            extra="H = max of the thickness sum(alpha dy)",
        ),
        cc.arrest_check(dep, tol["arrest"], tol["arrestWindow"]),
        cc.wall_check(dep),
        *cc.rest_checks(case, dep, tol, outdir),
    ]
    checks.append(
        cc.volume_check(
            case,
            wedge_volume(col),
            "granular volume (solver)",
            f"the wedge's tan(w/2) R0^2 H0 (w = {col.wedge_angle:g} deg)",
            tol["mass"],
        )
    )
    Vaxi, Vaxi0 = dep.volume(-1), math.pi * col.L0**2 * col.H0
    checks.append(
        Check(
            "deposit volume 2 pi r dr",
            Vaxi,
            Vaxi0,
            float(abs(Vaxi / Vaxi0 - 1)),
            tol["mass"],
            unit="m3",
            note="sum h(r) pi (r_out^2 - r_in^2) of the final deposit against the cylinder pi R0^2 H0",
        )
    )
    cc.plot_deposit([dep], outdir / "columnCollapse3D_deposit.png", fits=RUNOUT_FITS, length="R_0", x="r")
    return checks
