"""ektFoam: granular mu(I) rheology from extended kinetic theory (Berzi & Vescovi 2015).

The theory (:class:`EKT`) is the reference every other part of the project -- the
C++ viscosity model, the lookup tables, the tutorial validations -- is checked against.
Table I functions are in :mod:`ektfoam.theory`; closed-form laws in :mod:`ektfoam.laws`;
the well-posedness analysis in :mod:`ektfoam.wellposedness`.
"""

from __future__ import annotations

from importlib.metadata import PackageNotFoundError, version

from .laws import JopFit, JopForterrePouliquen, fit_jop
from .model import EKT, EKTState
from .theory import NU_DENSE, NU_FREEZE, NU_RCP
from .wellposedness import RegularisedEKT, WellPosedness, ill_posed_ranges, well_posedness

try:
    __version__ = version("ektfoam")
except PackageNotFoundError:  # running from a source tree without installing
    __version__ = "0.0.0+unknown"

__all__ = [
    "__version__",
    "EKT",
    "EKTState",
    "NU_RCP",
    "NU_FREEZE",
    "NU_DENSE",
    "JopForterrePouliquen",
    "JopFit",
    "fit_jop",
    "RegularisedEKT",
    "WellPosedness",
    "well_posedness",
    "ill_posed_ranges",
]
