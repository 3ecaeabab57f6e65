"""Wall models of the non-local EKT solver: what a boundary does to slip and fluctuation energy.

A wall enters the steady 1D problems through two relations at the wall (units: lengths in d,
velocities in a reference speed, ``P = p/rho_p``, ``V = T^1/2``, ``mu = s/p`` at the wall):

* the slip velocity ``u_slip`` of the grains relative to the wall;
* the net flux of fluctuation energy *into the flow*, written ``q_in = P V B_w(nu, mu)``.

Every term of Johnson & Jackson's conditions turns out to be ``P V`` times a function of the
wall's volume fraction and stress ratio, once ``g0`` is eliminated with ``p = rho_p f1 T``
(``nu g0 = P / (c1 nu V^2)``): the energy balance stays homogeneous in V, which is what makes a
threshold for h_stop derivable in closed form (docs/non-local.md).

Johnson & Jackson (1987), J. Fluid Mech. 176, 67, in the form of OpenFOAM's kineticTheoryModels
(``JohnsonJacksonParticleSlip`` / ``JohnsonJacksonParticleTheta``), dimensional:

* shear stress ``s_w = (pi sqrt(3)/6) phi' (nu/nu_max) rho_p g0 T^1/2 u_slip``;
* energy into the flow ``q_in = s_w u_slip - (pi sqrt(3)/4) (nu/nu_max) (1 - e_w^2) rho_p g0 T^3/2``
  (OpenFOAM writes the same as a mixed condition on Theta with refValue
  ``(2/3) phi' |u|^2 / (1 - e_w^2)``).

Note on OpenFOAM's slip condition: v1912's ``JohnsonJacksonParticleSlip`` sets the phase's
``nu dU/dn`` from ``pi alpha g0 phi' sqrt(3 Theta)/(6 alphaMax)``; multiplied by the phase
stress factor ``alpha rho`` this carries ``alpha^2`` where Johnson & Jackson have ``nu`` once.
ektFoam follows Johnson & Jackson (its s is the mixture stress).
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass

from .. import checks
from ..checks import Range

__all__ = ["Wall", "NoSlipAdiabatic", "JohnsonJackson", "parse_wall", "as_wall", "WALL_RANGES", "WALL_FORM"]

#: Legal ranges of the Johnson-Jackson coefficients, stated once for Python: the C++ reader's
#: (``ektWall::read`` in src/ektRheology/boundaryConditions/ektWallConstants/ektWallConstants.C,
#: which JohnsonJacksonEKTTheta and JohnsonJacksonEKTSlip share). :class:`JohnsonJackson`,
#: :func:`parse_wall` (``--base jj:...``) and every message use this table;
#: tests/python/non_local/test_wall_ranges.py reads the C++ source and checks they agree, and
#: tests/openfoam/test_wall_ranges_cpp.py runs the C++ refusal at each bound.
WALL_RANGES: dict[str, Range] = {
    "specularity": Range(0.0, 1.0, lo_open=True),  # ektIO::range::leftOpen(0, 1)
    "restitution": Range(0.0, 1.0),  # ektIO::range::closed(0, 1)
    "nu_max": Range(0.4, 0.64, lo_open=True, hi_open=True),  # ektIO::range::open(0.4, 0.64)
}
#: what each coefficient is (quoted in the messages)
_MEANING = {
    "specularity": "specularity coefficient phi'; 0 is a perfectly smooth wall, which cannot hold a sheared layer",
    "restitution": "particle-wall restitution e_w",
    "nu_max": "packing of the wall's g0; default the material's nu_s",
}
#: the command-line form of a wall (``--base``)
WALL_FORM = "'noslip' or 'jj:specularity=S,restitution=E[,nu_max=N]'"

_PI_SQRT3 = math.pi * math.sqrt(3.0)


class Wall:
    """Base of the wall models: slip and energy flux per ``P V`` (see the module docstring)."""

    #: short name used on the command line and in every output
    name = "wall"

    def slip_factor(self, nu: float, mu: float, c1: float) -> float:  # pragma: no cover - abstract
        """``u_slip / V`` at the wall (V = T^1/2 in the same velocity unit)."""
        raise NotImplementedError

    def flux_factor(self, nu: float, mu: float, c1: float) -> float:  # pragma: no cover - abstract
        """``B_w = q_in / (P V)``: > 0 the wall feeds fluctuation energy to the flow, < 0 it drains it."""
        raise NotImplementedError

    def describe(self) -> str:  # pragma: no cover - abstract
        """The wall as the ``--base`` string that reproduces it."""
        raise NotImplementedError

    def as_dict(self) -> dict[str, object]:  # pragma: no cover - abstract
        raise NotImplementedError


@dataclass(frozen=True)
class NoSlipAdiabatic(Wall):
    """No slip and no flux of fluctuation energy (``--base noslip``).

    The limit of a very rough wall that neither produces nor dissipates agitation. On an incline
    it gives no stopping height: a layer flows at any depth (docs/non-local.md).
    """

    name = "noslip"

    def slip_factor(self, nu: float, mu: float, c1: float) -> float:
        return 0.0

    def flux_factor(self, nu: float, mu: float, c1: float) -> float:
        return 0.0

    def describe(self) -> str:
        return "noslip"

    def as_dict(self) -> dict[str, object]:
        return {"model": "noslip"}


@dataclass(frozen=True)
class JohnsonJackson(Wall):
    """Johnson & Jackson (1987) bumpy/frictional wall (``--base jj:specularity=P,restitution=E``).

    Parameters
    ----------
    specularity : float
        Specularity coefficient phi' [-], in (0, 1]: the fraction of collisions that transfer
        tangential momentum (0 = perfectly smooth wall, which bears no shear stress).
    restitution : float
        Particle-wall restitution e_w [-], in [0, 1] (1: the wall dissipates nothing).
    nu_max : float
        Packing limit in the factor nu/nu_max [-], in (0.4, 0.64) as in the C++ conditions;
        ``None`` takes the material's shear rigidity nu_s, where this theory's g0 diverges.
        The legal ranges are :data:`WALL_RANGES`, the C++ reader's.

    Notes
    -----
    With ``nu g0 = P/(c1 nu V^2)``:

    * ``u_slip / V = 6 mu c1 nu nu_max / (pi sqrt(3) phi')``
    * ``B_w = 6 mu^2 c1 nu nu_max / (pi sqrt(3) phi') - pi sqrt(3) (1 - e_w^2) / (4 c1 nu nu_max)``

    The wall is a net sink (``B_w < 0``) when ``phi' (1 - e_w^2) > 8 mu^2 c1^2 nu^2 nu_max^2 / pi^2``.
    """

    specularity: float
    restitution: float
    nu_max: float | None = None
    name = "jj"

    def __post_init__(self) -> None:
        for key in ("specularity", "restitution", "nu_max"):
            value = getattr(self, key)
            if key == "nu_max" and value is None:
                continue
            checks.real(key, value, WALL_RANGES[key], what=_MEANING[key])

    def _nm(self, nu_s: float) -> float:
        return checks.real("nu_s", nu_s) if self.nu_max is None else float(self.nu_max)

    def _resolved(self) -> float:
        if self.nu_max is None:
            raise checks.InputError(
                f"nu_max = None on {self!r} (the material's nu_s, not known to the wall); "
                "legal: a resolved wall, with_nu_max(nu_s) first"
            )
        return float(self.nu_max)

    def with_nu_max(self, nu_s: float) -> JohnsonJackson:
        """This wall with ``nu_max`` resolved (the material's nu_s when not given)."""
        return JohnsonJackson(self.specularity, self.restitution, self._nm(nu_s))

    def slip_factor(self, nu: float, mu: float, c1: float) -> float:
        return 6.0 * mu * c1 * nu * self._resolved() / (_PI_SQRT3 * self.specularity)

    def flux_factor(self, nu: float, mu: float, c1: float) -> float:
        nm = self._resolved()
        production = 6.0 * mu * mu * c1 * nu * nm / (_PI_SQRT3 * self.specularity)
        dissipation = _PI_SQRT3 * (1.0 - self.restitution**2) / (4.0 * c1 * nu * nm)
        return production - dissipation

    def sink_threshold_mu(self, nu: float, c1: float) -> float:
        """Stress ratio below which this wall drains energy at volume fraction nu: ``B_w(nu, mu) < 0``."""
        nm = self._resolved()
        return math.pi * math.sqrt(self.specularity * (1.0 - self.restitution**2) / 8.0) / (c1 * nu * nm)

    def describe(self) -> str:
        out = f"jj:specularity={self.specularity:g},restitution={self.restitution:g}"
        return out + (f",nu_max={self.nu_max:g}" if self.nu_max is not None else "")

    def as_dict(self) -> dict[str, object]:
        return {"model": "jj", "specularity": self.specularity, "restitution": self.restitution, "nu_max": self.nu_max}


_KEYS = {
    "specularity": "specularity",
    "phi": "specularity",
    "restitution": "restitution",
    "e_w": "restitution",
    "nu_max": "nu_max",
}


def parse_wall(text: str) -> Wall:
    """A wall model from its command-line form.

    ``noslip`` or ``jj:specularity=S,restitution=E[,nu_max=N]`` (aliases ``phi``, ``e_w``), each
    coefficient in its legal range (:data:`WALL_RANGES`, the C++ conditions').

    Raises
    ------
    ValueError
        Unknown model or keyword, a coefficient given twice (also through an alias), missing or
        non-numeric values, values out of range; the message names the offending part and the
        legal form.

    Examples
    --------
    >>> parse_wall("jj:specularity=0.5,restitution=0.6")
    JohnsonJackson(specularity=0.5, restitution=0.6, nu_max=None)
    """
    form = WALL_FORM
    if not isinstance(text, str):
        raise checks.InputError(f"base = {text!r} is of type {type(text).__name__}; legal: {form}")
    t = text.strip()
    if t == "noslip":
        return NoSlipAdiabatic()
    m = re.fullmatch(r"(jj|johnsonjackson)\s*:\s*(.*)", t, flags=re.IGNORECASE)
    if not m:
        raise checks.InputError(f"base {text!r} is not a wall model: use {form}")
    values: dict[str, float] = {}
    given: dict[str, str] = {}
    for item in filter(None, (i.strip() for i in m.group(2).split(","))):
        if "=" not in item:
            raise checks.InputError(f"base {text!r}: {item!r} is not key=value; use {form}")
        k, v = (p.strip() for p in item.split("=", 1))
        if k not in _KEYS:
            raise checks.InputError(
                f"base {text!r}: unknown parameter {k!r}; legal: specularity (phi), restitution (e_w), nu_max"
            )
        key = _KEYS[k]
        if key in given:
            raise checks.InputError(
                f"base {text!r}: {key} is given twice ({given[key]} and {k}={v}); legal: each parameter once"
            )
        given[key] = f"{k}={v}"
        try:
            number = float(v)
        except ValueError:
            raise checks.InputError(f"base {text!r}: {k} = {v!r} is not a number") from None
        try:
            values[key] = checks.real(key, number, WALL_RANGES[key], what=_MEANING[key])
        except checks.InputError as exc:
            raise checks.InputError(f"base {text!r}: {exc}") from None
    missing = [k for k in ("specularity", "restitution") if k not in values]
    if missing:
        raise checks.InputError(f"base {text!r}: missing {', '.join(missing)}; use {form}")
    return JohnsonJackson(values["specularity"], values["restitution"], values.get("nu_max"))


def as_wall(value: object, name: str = "base") -> Wall:
    """``value`` if it is a :class:`Wall`; else an InputError naming the argument and what is legal.

    A string is refused with the hint to parse it (``parse_wall``): the API takes wall objects,
    the command line their text form.
    """
    legal = "a Wall: NoSlipAdiabatic() or JohnsonJackson(specularity, restitution[, nu_max])"
    if isinstance(value, str):
        legal += f"; parse_wall(text) turns the command-line form {WALL_FORM} into one"
    return checks.kind(name, value, Wall, legal)
