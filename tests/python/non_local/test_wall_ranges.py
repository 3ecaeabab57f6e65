"""One legal range per Johnson-Jackson wall coefficient, in both languages (issue 25, class 4).

The C++ boundary conditions (JohnsonJacksonEKTTheta, JohnsonJacksonEKTSlip) are authoritative:
their reader ``ektWall::read`` (src/ektRheology/boundaryConditions/ektWallConstants) checks each
coefficient against an ``ektIO::range``. These tests read those ranges from the C++ source and
check that the Python wall (``JohnsonJackson``) and the command line's ``--base jj:...``
(``parse_wall``) refuse exactly the values the C++ refuses, at and around each bound.
tests/openfoam/test_wall_ranges_cpp.py runs the C++ refusal itself on the same values.
"""
from __future__ import annotations

import math
import re
from pathlib import Path

import pytest

from ektfoam.errors import InputError
from ektfoam.non_local import JohnsonJackson, parse_wall
from ektfoam.non_local.walls import WALL_RANGES

ROOT = Path(__file__).resolve().parents[3]
CPP_DIR = ROOT / "src" / "ektRheology" / "boundaryConditions"
KEYS = ("specularity", "restitution", "nu_max")
#: ektIO::range constructors -> (lo open, hi open); ge/gt have no upper bound
KINDS = {"closed": (False, False), "open": (True, True), "leftOpen": (True, False), "rightOpen": (False, True)}


def cpp_ranges() -> dict[str, tuple[float, float, bool, bool]]:
    """{keyword: (lo, hi, lo_open, hi_open)} as the C++ wall reader checks them."""
    text = "\n".join(p.read_text() for p in sorted(CPP_DIR.rglob("*.C")))
    found = {}
    for key in KEYS:
        m = re.findall(rf'"{key}"\s*,\s*\w+\s*,\s*ektIO::range::(\w+)\s*\(\s*([^,()]+?)\s*,\s*([^,()]+?)\s*\)', text)
        assert m, f"no ektIO::range for '{key}' in {CPP_DIR}: the C++ reader changed form, update this test"
        assert len(set(m)) == 1, f"'{key}' is read with different ranges in the C++ sources: {sorted(set(m))}"
        kind, lo, hi = m[0]
        assert kind in KINDS, f"'{key}': range kind {kind!r} not known to this test"
        found[key] = (float(lo), float(hi), *KINDS[kind])
    return found


CPP = cpp_ranges()


def _legal_in_cpp(key: str, v: float) -> bool:
    lo, hi, lo_open, hi_open = CPP[key]
    return math.isfinite(v) and (v > lo if lo_open else v >= lo) and (v < hi if hi_open else v <= hi)


def _probes(key: str) -> list[float]:
    """Each bound, one ulp either side, a little either side, and out-of-band values."""
    lo, hi, _, _ = CPP[key]
    out = [lo, hi, math.nextafter(lo, -math.inf), math.nextafter(lo, math.inf),
           math.nextafter(hi, -math.inf), math.nextafter(hi, math.inf),
           lo - 0.01, lo + 0.01, hi - 0.01, hi + 0.01, 0.5 * (lo + hi), -1.0, 2.0, math.inf, math.nan]
    return out


def test_python_states_the_cpp_ranges_once():
    for key in KEYS:
        r = WALL_RANGES[key]
        assert (r.lo, r.hi, r.lo_open, r.hi_open) == CPP[key], key
    # the values the issue named: nu_max 0.3 was accepted by Python, refused by C++ (legal 0.4 < nu_max < 0.64)
    assert not _legal_in_cpp("nu_max", 0.3) and not _legal_in_cpp("nu_max", 0.7)


def _wall_args(key: str, v: float) -> dict[str, float]:
    args = {"specularity": 1.0, "restitution": 0.7}
    args[key] = v
    return args


@pytest.mark.parametrize("key", KEYS)
def test_python_wall_refuses_what_cpp_refuses(key):
    for v in _probes(key):
        args = _wall_args(key, v)
        if _legal_in_cpp(key, v):
            assert getattr(JohnsonJackson(**args), key) == v
        else:
            with pytest.raises(InputError) as err:
                JohnsonJackson(**args)
            text = str(err.value)
            assert text.startswith(f"{key} = ") and "legal range" in text and "\n" not in text, text
            assert WALL_RANGES[key].interval() in text, text


@pytest.mark.parametrize("key", KEYS)
def test_command_line_base_refuses_what_cpp_refuses(key):
    for v in _probes(key):
        args = _wall_args(key, v)
        text = "jj:" + ",".join(f"{k}={x!r}" for k, x in args.items())
        if _legal_in_cpp(key, v):
            assert getattr(parse_wall(text), key) == v
        else:
            with pytest.raises(InputError) as err:
                parse_wall(text)
            msg = str(err.value)
            assert msg.startswith(f"base {text!r}: {key} = ") and "legal range" in msg, msg
            assert WALL_RANGES[key].interval() in msg, msg
