"""The slope-release validation's readers and measures (ektfoam.validation.slope_release) on
profiles worked out by hand. No OpenFOAM needed; the run itself is
tests/openfoam/test_slope_release.py.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from ektfoam.validation import slope_release as sr


def _release(tmp_path: Path, **override) -> Path:
    case = tmp_path / "c"
    (case / "constant").mkdir(parents=True)
    v = {"theta": 23, "g": 9.81, "h_stop": 3.6e-3, "L0": 1.44e-2, "H0": 7.2e-3, "dx": 4.5e-4,
         "Lx": 6.48e-2, "timeScale": math.sqrt(3.6e-3 / 9.81)}
    v.update(override)
    body = "".join(f"{k} {val};\n" for k, val in v.items() if val is not None)
    (case / "constant" / "release").write_text("FoamFile { version 2.0; format ascii; class dictionary; object release; }\n" + body)
    return case


def test_tail_of_a_deposit_drawn_by_hand():
    """A deposit 2 mm thick to x = 10 mm, a linear snout to 0 at 12 mm: the front at one tenth of
    h_stop (0.36 mm) lies on the snout at 12 - 2 * 0.36/2 = 11.64 mm; the tail (0.3 .. 0.7 of the
    front) is all 2 mm."""
    x = (np.arange(40) + 0.5) * 0.5e-3
    h = np.where(x < 10e-3, 2e-3, np.clip(2e-3 * (12e-3 - x) / 2e-3, 0, None))
    rear, front, tail = sr.tail_of(x, h, 0.36e-3, (0.3, 0.7))
    assert rear == 0.0
    assert front == pytest.approx(12e-3 - 0.36e-3, rel=1e-12)  # linear between columns on a linear snout
    assert tail == pytest.approx(2e-3, rel=1e-12)


def test_tail_is_the_median_over_its_range_not_the_back_wall_heap():
    """A heap against the back wall (x < 3 mm, 5 mm thick) does not enter the tail of 0.3 .. 0.7.
    The last full column is centred at 14.75 mm, the next empty at 15.25 mm: the front at 1e-4 m
    lies 0.9 of the way, at 15.2 mm."""
    x = (np.arange(40) + 0.5) * 0.5e-3
    h = np.where(x < 3e-3, 5e-3, np.where(x < 15e-3, 1e-3, 0.0))
    rear, front, tail = sr.tail_of(x, h, 1e-4, (0.3, 0.7))
    assert rear == 0.0 and front == pytest.approx(15.2e-3, rel=1e-12)
    assert tail == pytest.approx(1e-3)


def test_a_deposit_that_slid_away_from_the_back_wall():
    """Grains 1 mm thick from x = 5 mm to the far wall (20 mm): the rear at 5 mm (interpolated at
    h_front = 0.5 mm between the columns at 4.75 and 5.25 mm), the front the last column (the far
    wall reached), the tail 1 mm; nothing above h_front: no deposit."""
    x = (np.arange(40) + 0.5) * 0.5e-3
    h = np.where(x > 5e-3, 1e-3, 0.0)
    rear, front, tail = sr.tail_of(x, h, 0.5e-3, (0.3, 0.7))
    assert rear == pytest.approx(5e-3, rel=1e-12) and front == x[-1] and tail == 1e-3
    rear, front, tail = sr.tail_of(x, np.zeros_like(x), 0.5e-3, (0.3, 0.7))
    assert math.isnan(rear) and math.isnan(front) and tail == 0.0


def test_exponent_of_a_power_law_and_of_a_deposit_at_rest(tmp_path):
    rel = sr.read_release(_release(tmp_path))
    t = np.linspace(1.0, 8.0, 30)
    x = np.zeros(1)

    def deposit(tail):
        return sr.SlopeDeposit(rel, "granularMuI", t, x, [x] * t.size, np.zeros_like(t), np.ones_like(t), tail, (0.3, 0.7))

    assert deposit(2e-3 * t ** (-2.0 / 3.0)).exponent(0.5) == pytest.approx(2.0 / 3.0, rel=1e-10)
    assert deposit(np.full_like(t, 3.6e-3)).exponent(0.5) == pytest.approx(0.0, abs=1e-12)
    assert math.isnan(deposit(np.zeros_like(t)).exponent(0.5))


def test_the_free_run_ends_when_the_front_reaches_the_far_wall(tmp_path):
    """Lx = 64.8 mm, dx = 0.45 mm: the front within 2 cells (0.9 mm) of the far wall from the 20th
    of 30 times on; the free run ends at the 19th (index 18), and the exponent is fitted there."""
    rel = sr.read_release(_release(tmp_path))
    t = np.linspace(1.0, 8.0, 30)
    front = np.where(np.arange(30) >= 19, rel.Lx - 0.5 * rel.dx, 0.5 * rel.Lx)
    tail = np.where(np.arange(30) <= 18, 2e-3 * t ** (-2.0 / 3.0), 1e-3)
    dep = sr.SlopeDeposit(rel, "granularMuI", t, np.zeros(1), [np.zeros(1)] * 30, np.zeros(30), front, tail, (0.3, 0.7))
    assert dep.free_end() == 18
    assert dep.exponent(0.5, dep.free_end()) == pytest.approx(2.0 / 3.0, rel=1e-10)
    never = sr.SlopeDeposit(rel, "granularMuI", t, np.zeros(1), [np.zeros(1)] * 30, np.zeros(30), 0 * front, tail, (0.3, 0.7))
    assert never.free_end() == 29


def test_read_release_and_its_errors(tmp_path):
    rel = sr.read_release(_release(tmp_path))
    assert rel.g_normal == pytest.approx(9.81 * math.cos(math.radians(23)), rel=1e-14)
    assert rel.theta == 23 and rel.h_stop == 3.6e-3
    with pytest.raises(FileNotFoundError, match="constant/release: missing; it is written by the case's Allrun"):
        sr.read_release(tmp_path / "nothing")
    with pytest.raises(ValueError, match=r"missing entries \['h_stop'\]"):
        sr.read_release(_release(tmp_path / "a", h_stop=None))
    with pytest.raises(ValueError, match="theta 95 deg"):
        sr.read_release(_release(tmp_path / "b", theta=95))


@pytest.mark.parametrize("raw", ["0.3", ("a", "b"), (0.1, 0.2, 0.3)])
def test_tail_range_must_be_two_numbers(raw):
    with pytest.raises(ValueError, match="tailRange .* must be two numbers"):
        sr._tail_range({"tailRange": raw})
