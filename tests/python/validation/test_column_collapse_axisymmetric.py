"""The axisymmetric column-collapse validation (kind columnCollapseAxisymmetric) without a solver.

The published fits are worked out by hand here from the numbers quoted in the module's
docstring (Lube et al. 2004: 1.24 a, 1.6 a^(1/2), 0.88 a^(1/6); Lajeunesse et al. 2004 as
quoted by Staron & Hinch 2005: 1.0 a, 2.0 a^(1/2), plateau 0.74); the measure 2 pi r dr is
checked against the volume of simple shapes (a disc, a cone).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from ektfoam.studies import collapse_sweep as cs
from ektfoam.validation import column_collapse as cc
from ektfoam.validation import column_collapse_axisymmetric as cca
from ektfoam.validation.spec import KINDS

ROOT = Path(__file__).resolve().parents[3]


def test_fits_by_hand():
    assert cca.runout_lube2004(1.0) == pytest.approx(1.24)
    assert cca.runout_lube2004(4.0) == pytest.approx(3.2)  # 1.6 x 4^(1/2)
    assert cca.runout_lajeunesse2004(0.5) == pytest.approx(0.5)
    assert cca.runout_lajeunesse2004(2.25) == pytest.approx(3.0)  # 2.0 x 1.5
    assert cca.height_lube2004(0.5) == pytest.approx(0.5)  # summit untouched
    assert cca.height_lube2004(64.0) == pytest.approx(1.76)  # 0.88 x 64^(1/6) = 0.88 x 2
    # Lube's two branches meet at a = 0.88^(6/5) = 0.8579
    a_star = 0.88**1.2
    assert cca.height_lube2004(a_star) == pytest.approx(a_star, rel=1e-12)
    assert cca.height_lajeunesse2004(0.7) == pytest.approx(0.7)
    assert cca.height_lajeunesse2004(3.0) == pytest.approx(0.74)
    with pytest.raises(ValueError, match="aspect ratio"):
        cca.runout_lube2004(-1.0)


def test_height_band_check_orders_the_fits():
    # a = 1: Lajeunesse 0.74 below Lube 0.88; widened 0.4: 0.444 .. 1.232, centre 0.838
    c = cca.HEIGHT_FITS
    check = cc.band_check("deposit height H/R0", 1.0, 0.6, c, 0.4)
    assert check.reference == pytest.approx(0.5 * (0.6 * 0.74 + 1.4 * 0.88))
    assert check.error == pytest.approx(abs(0.6 - 0.838) / 0.394)
    assert check.passed
    assert "0.74 Lajeunesse 2004 .. 0.88 Lube 2004" in check.note
    # at a = 0.5 the runout fits swap order: Lajeunesse 0.5 < Lube 0.62
    low = cc.band_check("runout", 0.5, 0.3, cca.RUNOUT_FITS, 0.25)
    assert "0.5 Lajeunesse 2004 .. 0.62 Lube 2004" in low.note
    assert not low.passed  # below 0.75 x 0.5
    with pytest.raises(ValueError, match="band"):
        cc.band_check("runout", 1.0, 1.0, cca.RUNOUT_FITS, 1.5)


def _deposit(h_rows: list[np.ndarray], dx: float, geometry: str = "axisymmetric") -> cc.Deposit:
    n = h_rows[0].size
    col = cc.Column(Path("."), 1.0, 4 * dx, 4 * dx, dx, n * dx, 10 * dx, 1.0, geometry, 5.0)
    x = (np.arange(n) + 0.5) * dx
    times = np.arange(len(h_rows), dtype=float)
    fronts = np.array([cc.front_position(x, h, 0.5 * dx) for h in h_rows])
    return cc.Deposit(col, times, fronts, np.array([h.max() for h in h_rows]), x, h_rows)


def test_measure_is_two_pi_r_dr():
    dx = 0.01
    # a disc of thickness 0.02 over the 8 rings: pi (8 dx)^2 x 0.02 (the ring areas telescope)
    disc = _deposit([np.full(8, 0.02)], dx)
    assert disc.volume() == pytest.approx(math.pi * (8 * dx) ** 2 * 0.02, rel=1e-12)
    # a cone of height 1 on radius 1, sampled on 2000 rings: pi/3 to O(dx^2)
    n = 2000
    r = (np.arange(n) + 0.5) / n
    cone = _deposit([1.0 - r], 1.0 / n)
    assert cone.volume() == pytest.approx(math.pi / 3, rel=1e-6)
    # the planar measure of the same profile is its area, 1/2
    flat = _deposit([1.0 - r], 1.0 / n, geometry="planar")
    assert flat.volume() == pytest.approx(0.5, rel=1e-6)


def test_measure_refuses_a_mesh_that_is_not_the_wedge():
    dep = _deposit([np.ones(8)], 0.01)
    dep.column.Lx = 9 * 0.01  # 8 columns do not fill 9 dx
    with pytest.raises(ValueError, match="do not fill the domain radius"):
        dep.measure()


def test_arrest_weighs_by_radius():
    # the same thickness change far out counts more than near the axis (ring area ~ r);
    # times 0..5: the last 20 % starts at t = 4 (the last base profile)
    dx = 1.0
    base = np.ones(10)
    near, far = base.copy(), base.copy()
    near[0] += 0.5
    far[9] += 0.5
    a_near = cc.arrest_check(_deposit([base] * 5 + [near], dx), 0.02).simulated
    a_far = cc.arrest_check(_deposit([base] * 5 + [far], dx), 0.02).simulated
    # ring areas pi (1 - 0) and pi (100 - 81): 1 and 19 (units of pi), volume 100 + the change
    assert a_near == pytest.approx(0.5 * 1 / (100 + 0.5 * 1))
    assert a_far == pytest.approx(0.5 * 19 / (100 + 0.5 * 19))


def test_wedge_volume_by_hand():
    col = cc.Column(Path("."), 1.0, 0.05, 0.05, 0.003125, 0.175, 0.0625, 0.0714, "axisymmetric", 5.0)
    assert cca.wedge_volume(col) == pytest.approx(math.tan(math.radians(2.5)) * 0.05**3, rel=1e-12)
    col.wedge_angle = 0.0
    with pytest.raises(ValueError, match="wedgeAngle"):
        cca.wedge_volume(col)


def test_read_column_geometry(tmp_path):
    case = tmp_path / "c"
    (case / "constant").mkdir(parents=True)
    entries = "aspectRatio 2; H0 0.1; dx 0.003125; Lx 0.3; Ly 0.125; timeScale 0.1;"
    (case / "constant" / "column").write_text(f"columnGeometry axisymmetric; R0 0.05; wedgeAngle 5; {entries}")
    col = cc.read_column(case)
    assert (col.geometry, col.L0, col.wedge_angle) == ("axisymmetric", 0.05, 5.0)
    (case / "constant" / "column").write_text(f"columnGeometry axisymmetric; R0 0.05; {entries}")
    with pytest.raises(ValueError, match="wedgeAngle"):
        cc.read_column(case)
    (case / "constant" / "column").write_text(f"columnGeometry spherical; R0 0.05; {entries}")
    with pytest.raises(ValueError, match="spherical"):
        cc.read_column(case)
    (case / "constant" / "column").write_text(f"L0 0.05; {entries}")
    assert cc.read_column(case).geometry == "planar"


def test_kind_and_sweep_geometry():
    assert KINDS["columnCollapseAxisymmetric"] == cca.__name__
    g3 = cs.geometry_of(ROOT / "tutorials" / "columnCollapse3D")
    g2 = cs.geometry_of(ROOT / "tutorials" / "columnCollapse")
    assert g3.length == "R0" and [f.label for f in g3.runout] == ["Lube 2004", "Lajeunesse 2004"]
    assert g2.length == "L0" and [f.label for f in g2.runout] == ["Lube 2005", "Lajeunesse 2005"]
    run = cs.SweepRun(a=1.0, case="x", returncode=0, wall_time=0.0, runout=1.3, height=0.6, cells=1120, steps=5)
    head, _, row = cs.table([run], g3).splitlines()
    assert "(L-R0)/R0 sim" in head and "H/R0 Lajeunesse" in head
    assert "| 1.24 | 2 |" in row and "| 0.88 | 0.74 |" in row


def test_front_threshold_half_cell_or_grains(tmp_path):
    case = tmp_path / "c"
    (case / "system").mkdir(parents=True)
    (case / "constant").mkdir()
    col = cc.Column(case, 1.0, 0.05, 0.05, 0.004, 0.2, 0.0625, 0.07, "axisymmetric", 5.0)
    assert cc.front_threshold(case, col) == pytest.approx(0.002)            # no spec: half a cell
    (case / "system" / "ektValidation").write_text("kind columnCollapseAxisymmetric; frontGrains 2;")
    with pytest.raises(ValueError, match="grain diameter d"):
        cc.front_threshold(case, col)
    (case / "constant" / "transportProperties").write_text(
        "phases (granular air); granular { transportModel granularMuI; granularMuICoeffs { d 1e-3; } }"
    )
    assert cc.front_threshold(case, col) == pytest.approx(2e-3)             # 2 grains of 1 mm
    (case / "system" / "ektValidation").write_text("kind columnCollapseAxisymmetric; frontGrains 100;")
    with pytest.raises(ValueError, match="below H0"):
        cc.front_threshold(case, col)
