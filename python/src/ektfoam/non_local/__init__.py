"""Non-local extended kinetic theory: the fluctuation energy balance with conduction.

The local mu(I) of :class:`ektfoam.EKT` is the special case where production equals
dissipation (the seed's Eq. 4). This sub-package solves the full steady balance in 1D:
:func:`incline` (a layer on a slope, free surface on top), :func:`couette` (plane shear
between walls), the stopping height :func:`hstop` and the flow rule. It is the reference the
OpenFOAM non-local model is validated against. (Named ``non_local`` because ``nonlocal`` is a
Python keyword.) Equations, wall conditions and studies: ``docs/non-local.md``.
"""

from __future__ import annotations

from .grains import Grains
from .hstop import HStop, flow_rule_point, hstop, hstop_linear, theta_2, theta_window
from .layers import NoSteadyFlow, Profile, bagnold_profile, couette, incline, incline_continued
from .walls import JohnsonJackson, NoSlipAdiabatic, Wall, parse_wall

__all__ = [
    "Grains",
    "Wall",
    "NoSlipAdiabatic",
    "JohnsonJackson",
    "parse_wall",
    "Profile",
    "NoSteadyFlow",
    "incline",
    "incline_continued",
    "couette",
    "bagnold_profile",
    "HStop",
    "hstop",
    "hstop_linear",
    "theta_2",
    "theta_window",
    "flow_rule_point",
]
