"""Argument checks of the public API: one rule and one wording for every function.

Every public function of the package (theory, laws, model, non_local, tables) checks its
arguments with these helpers *before* any work, so that a bad argument -- None, a string, NaN,
a tuple of the wrong length, an object of the wrong kind, a number out of range -- is refused
the same way everywhere: an :class:`ektfoam.errors.InputError` (a ``ValueError``, which the
``ektfoam`` command prints as one line with exit code 2) whose message names the argument,
the value given and what is legal::

    theta_deg = nan is not a number; legal range (0, 90) [deg]
    base = 'jj' is of type str; legal: a Wall: NoSlipAdiabatic() or JohnsonJackson(specularity, restitution) ...

A new public function inherits the rule by calling :func:`real`, :func:`positive`,
:func:`array`, :func:`kind`, :func:`choice`, :func:`pair` on its arguments first. Legal
intervals are :class:`Range` objects, so that a range is written once and quoted the same
way in every message (and compared with the C++ readers in the tests: the wall coefficients
of :mod:`ektfoam.non_local.walls`). A leaf module: it imports nothing of ektfoam but errors.
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Iterable
from typing import Any, NamedTuple, TypeVar

import numpy as np
import numpy.typing as npt

from .errors import InputError

__all__ = ["Range", "InputError", "real", "positive", "integer", "array", "kind", "choice", "pair"]

T = TypeVar("T")


def _num(v: float) -> str:
    """A bound as the C++ readers print it (``%.10g``)."""
    return "inf" if v == math.inf else "-inf" if v == -math.inf else f"{v:.10g}"


class Range(NamedTuple):
    """An interval of legal values, open or closed at either end (``ektIO::range`` in C++).

    Examples
    --------
    >>> r = Range(0.4, 0.64, lo_open=True, hi_open=True)
    >>> r.contains(0.5), r.contains(0.64), r.text("nu_max"), r.interval()
    (True, False, '0.4 < nu_max < 0.64', '(0.4, 0.64)')
    """

    lo: float = -math.inf
    hi: float = math.inf
    lo_open: bool = False
    hi_open: bool = False

    def contains(self, v: float) -> bool:
        """Is ``v`` legal? (NaN never is; an infinite end is open.)"""
        if v != v:
            return False
        ok_lo = v > self.lo if (self.lo_open or self.lo == -math.inf) else v >= self.lo
        ok_hi = v < self.hi if (self.hi_open or self.hi == math.inf) else v <= self.hi
        return ok_lo and ok_hi

    def text(self, name: str) -> str:
        """The range as an inequality, as the C++ readers print it: ``0.4 < nu_max < 0.64``."""
        left = "" if self.lo == -math.inf else f"{_num(self.lo)} {'<' if self.lo_open else '<='} "
        right = "" if self.hi == math.inf else f" {'<' if self.hi_open else '<='} {_num(self.hi)}"
        if not left and not right:
            return f"{name} finite"
        return f"{left}{name}{right}"

    def interval(self) -> str:
        """The range in interval notation: ``(0.4, 0.64)``, ``[0, 1]``, ``(0, inf)``."""
        lo_b = "(" if self.lo_open or self.lo == -math.inf else "["
        hi_b = ")" if self.hi_open or self.hi == math.inf else "]"
        return f"{lo_b}{_num(self.lo)}, {_num(self.hi)}{hi_b}"


#: (0, inf): a finite positive number
POSITIVE = Range(0.0, math.inf, lo_open=True)


def _suffix(unit: str, what: str) -> str:
    return (f" [{unit}]" if unit else "") + (f" ({what})" if what else "")


def _shown(value: object) -> str:
    text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


def real(name: str, value: object, legal: Range | None = None, *, unit: str = "", what: str = "") -> float:
    """``value`` as a float, refused unless it is a real number (not bool, not NaN) in ``legal``.

    Without ``legal`` any real number, infinities included, is accepted (NaN never).

    Examples
    --------
    >>> real("h", 0.01, POSITIVE, unit="m")
    0.01
    >>> real("h", None, POSITIVE, unit="m")
    Traceback (most recent call last):
    ...
    ektfoam.errors.InputError: h = None (NoneType) is not a number; legal range (0, inf) [m]
    """
    legal_text = f"; legal range {legal.interval()}" if legal is not None else "; legal: a real number"
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
        raise InputError(
            f"{name} = {_shown(value)} ({type(value).__name__}) is not a number{legal_text}{_suffix(unit, what)}"
        )
    v = float(value)
    if v != v:
        raise InputError(f"{name} = nan is not a number{legal_text}{_suffix(unit, what)}")
    if legal is not None and not legal.contains(v):
        raise InputError(f"{name} = {value!r} is outside the legal range {legal.interval()}{_suffix(unit, what)}")
    return v


def positive(name: str, value: object, *, unit: str = "", what: str = "") -> float:
    """A finite number > 0 (lengths, densities, gravity, tolerances)."""
    return real(name, value, POSITIVE, unit=unit, what=what)


def integer(name: str, value: object, lo: int, hi: int | None = None, *, what: str = "") -> int:
    """An integer (not bool) in ``[lo, hi]``."""
    legal = f"an integer >= {lo}" if hi is None else f"an integer in [{lo}, {hi}]"
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Integral):
        raise InputError(f"{name} = {_shown(value)} ({type(value).__name__}) is not an integer; legal: {legal}")
    v = int(value)
    if v < lo or (hi is not None and v > hi):
        raise InputError(f"{name} = {v!r} is outside the legal range: {legal}" + (f" ({what})" if what else ""))
    return v


def array(name: str, value: npt.ArrayLike, *, allow_nan: bool = False) -> npt.NDArray[np.float64]:
    """``value`` as a float64 array; booleans, strings, None, complex, objects and NaN are refused.

    ``allow_nan`` leaves NaN to the caller (which then names the row, as the table readers do).
    """
    legal = "legal: a real number or an array of real numbers"
    if isinstance(value, (bool, np.bool_, str, bytes)) or value is None:
        raise InputError(f"{name} = {_shown(value)} ({type(value).__name__}) is not a number; {legal}")
    try:
        arr = np.asarray(value)
    except Exception:  # ragged lists and the like
        raise InputError(
            f"{name} = {_shown(value)} is not an array of numbers (rows of unequal length?); {legal}"
        ) from None
    if arr.dtype.kind not in "iuf":
        raise InputError(f"{name} = {_shown(value)} (dtype {arr.dtype}) is not real numbers; {legal}")
    arr = arr.astype(np.float64, copy=False)
    if not allow_nan and np.isnan(arr).any():
        where = "" if arr.ndim == 0 else f" at index {tuple(int(i) for i in np.argwhere(np.isnan(arr))[0])}"
        raise InputError(f"{name} = nan{where} is not a number; {legal}")
    return arr


def kind(name: str, value: object, cls: type[T] | tuple[type, ...], legal: str) -> T:
    """``value`` if it is an instance of ``cls``; else refused: ``base = 'jj' is a str; legal: a Wall ...``."""
    if not isinstance(value, cls):
        raise InputError(f"{name} = {_shown(value)} is of type {type(value).__name__}; legal: {legal}")
    return value  # type: ignore[return-value]


def provides(name: str, value: object, attributes: Iterable[str], legal: str) -> Any:
    """``value`` if it has every attribute in ``attributes`` (duck typing); else refused."""
    missing = [a for a in attributes if not hasattr(value, a)]
    if missing:
        lacks = ", ".join(missing[:3]) + (", ..." if len(missing) > 3 else "")
        raise InputError(f"{name} = {_shown(value)} is of type {type(value).__name__}, without {lacks}; legal: {legal}")
    return value


def choice(name: str, value: object, options: Iterable[str]) -> str:
    """One of ``options`` (strings), else refused listing them."""
    opts = tuple(options)
    if not isinstance(value, str) or value not in opts:
        raise InputError(f"{name} = {_shown(value)} is not legal; legal: one of {', '.join(map(repr, opts))}")
    return value


def pair(name: str, value: object, cls: type[T], legal: str) -> tuple[T, T]:
    """``value`` as a pair of ``cls`` (one instance is used twice); else refused with the length found."""
    if isinstance(value, cls):
        return value, value
    if not isinstance(value, (tuple, list)):
        raise InputError(f"{name} = {_shown(value)} is of type {type(value).__name__}; legal: {legal}")
    if len(value) != 2:
        raise InputError(f"{name} = {_shown(value)} has {len(value)} entries; legal: {legal}")
    for k, v in enumerate(value):
        kind(f"{name}[{k}]", v, cls, legal)
    return value[0], value[1]
