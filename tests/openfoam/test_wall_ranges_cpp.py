"""The C++ Johnson-Jackson conditions refuse exactly what the Python wall refuses (issue 25, class 4).

At and around each bound of each coefficient (the Python table ``WALL_RANGES``, itself compared
with the C++ source in tests/python/non_local/test_wall_ranges.py), the value is written into
the tutorial's base patch (0/Theta, and 0/U for the coefficients the slip condition reads too)
and the case is started: pimpleFoam refuses it at read time, naming the keyword and 'legal',
exactly when ``JohnsonJackson`` refuses it; a legal value runs its one step.
"""
from __future__ import annotations

import shutil
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent / "cases"))
import nonlocal_helpers as nh  # noqa: E402

from ektfoam.errors import InputError  # noqa: E402
from ektfoam.non_local import JohnsonJackson  # noqa: E402
from ektfoam.non_local.walls import WALL_RANGES  # noqa: E402

#: keywords both conditions read (the slip condition has no restitution)
BOTH = ("specularity", "nu_max")


def _values(key: str) -> list[float]:
    r = WALL_RANGES[key]
    return [r.lo, r.hi, r.lo + 0.01, r.hi - 0.01, r.lo - 0.01, r.hi + 0.01]


CASES = [(k, v) for k in WALL_RANGES for v in _values(k)]


def _python_refuses(key: str, value: float) -> bool:
    args = {"specularity": 1.0, "restitution": 0.7, key: value}
    try:
        JohnsonJackson(**args)
    except InputError:
        return True
    return False


@pytest.fixture(scope="module")
def base_case(openfoam, tmp_path_factory):
    return nh.make_case(tmp_path_factory.mktemp("wallranges") / "base", ny=4, end_time=0.001)


def _set(path: Path, key: str, value: float) -> None:
    text = path.read_text()
    entry = f"        {key} {value!r};\n"
    if f"        {key} " in text:
        nh.set_entry(path, key, repr(value))
    else:  # nu_max is optional: add it after the base patch's specularity
        path.write_text(text.replace("        specularity     1;\n", "        specularity     1;\n" + entry, 1))


@pytest.mark.parametrize("key,value", CASES, ids=[f"{k}={v:g}" for k, v in CASES])
def test_cpp_refuses_what_python_refuses(base_case, tmp_path, key, value):
    case = tmp_path / "c"
    shutil.copytree(base_case, case, ignore=shutil.ignore_patterns("log.*"))
    fields = ("Theta", "U") if key in BOTH else ("Theta",)
    for field in fields:
        _set(case / "0" / field, key, value)
    proc = nh.run(["pimpleFoam"], case, check=False)
    out = proc.stdout + proc.stderr
    if _python_refuses(key, value):
        assert proc.returncode != 0, f"C++ accepted {key} {value!r}, which Python refuses:\n{out[-1500:]}"
        assert f"'{key}'" in out and "legal" in out, out[-2000:]
    else:
        assert proc.returncode == 0, f"C++ refused {key} {value!r}, which Python accepts:\n{out[-2000:]}"
