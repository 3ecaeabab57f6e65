"""The silo validation's analysis (ektfoam.validation.silo) on histories worked out by hand."""
from __future__ import annotations

import math

import numpy as np
import pytest

from ektfoam.validation import silo

DZ = 2e-3
FILL = 7.5e-3 * DZ      # half silo, m3


def test_a_constant_rate_is_fitted_exactly():
    # the hourglass: V falls linearly at Q_half; Q = 2 Q_half / dz
    t = np.linspace(0, 1, 401)
    q_half = 0.6 * FILL                    # 60 % drained per second
    V = FILL - q_half * t
    dis = silo.discharge(t, V, FILL, 2 / DZ)
    assert dis.rate == pytest.approx(2 * q_half / DZ, rel=1e-12)
    assert dis.unsteadiness < 1e-10
    # the window 0.15 .. 0.6 of the fill drained: 0.25 .. 1 s
    assert dis.t_window[0] == pytest.approx(0.25, abs=3e-3)
    assert dis.t_window[1] == pytest.approx(1.0, abs=3e-3)
    assert dis.drained_end == pytest.approx(0.6)


def test_a_clepsydra_is_not_steady():
    # Torricelli: Q ~ sqrt(head), V = V0 (1 - t/tau)^2; over 15 .. 60 % drained the rate falls
    # from 2 sqrt(0.85)/tau to 2 sqrt(0.4)/tau of V0: its quarters differ by far more than 2 %
    tau = 2.0
    t = np.linspace(0, tau, 2001)
    V = FILL * (1 - t / tau) ** 2
    dis = silo.discharge(t, V, FILL, 2 / DZ)
    assert dis.unsteadiness > 0.1
    q = np.array(dis.quarters)
    assert np.all(np.diff(q) < 0)          # the rate falls with the head


def test_a_run_that_stops_before_the_window_ends_is_refused():
    t = np.linspace(0, 0.1, 50)
    V = FILL * (1 - t)                     # 10 % drained at the end
    with pytest.raises(ValueError, match="run longer"):
        silo.discharge(t, V, FILL, 2 / DZ)


@pytest.mark.parametrize("window", [(0.6, 0.15), (-0.1, 0.5), (0.2, 1.5)])
def test_a_bad_window_is_refused(window):
    t = np.linspace(0, 1, 100)
    with pytest.raises(ValueError, match="window"):
        silo.discharge(t, FILL * (1 - t), FILL, 2 / DZ, window)


def test_volume_history_reads_the_silo_zone_only(tmp_path):
    # the solver log of the tutorial: the zone's volIntegrate, and another region's that must
    # not be read
    lines = []
    for i, t in enumerate((0.001, 0.002, 0.003)):
        lines += [f"Time = {t}", "", "volFieldValue silo write:",
                  f"    volIntegrate(silo) of alpha.granular = {1.5e-5 - i * 1e-8}",
                  "volFieldValue granular write:", "    volIntegrate(region0) of alpha.granular = 2e-05", ""]
    log = tmp_path / "log.granularInterFoam"
    log.write_text("\n".join(lines) + "\nEnd\n")
    t, V = silo.volume_history(log)
    assert np.allclose(t, [0.001, 0.002, 0.003])
    assert np.allclose(V, [1.5e-5, 1.5e-5 - 1e-8, 1.5e-5 - 2e-8])


def test_volume_history_without_the_zone_says_what_is_missing(tmp_path):
    log = tmp_path / "log.granularInterFoam"
    log.write_text("Time = 0.001\n    volIntegrate(region0) of alpha.granular = 2e-05\nEnd\n")
    with pytest.raises(ValueError, match="regionType cellZone, name silo"):
        silo.volume_history(log)


def test_beverloo_constant_of_the_note_by_hand():
    # Q = C sqrt(g) (D - k d)^(3/2): D = 20 mm, d = 1 mm, Q = 1.19e-2 m2/s
    g, D, d, Q = 9.81, 0.02, 1e-3, 1.19e-2
    assert Q / (math.sqrt(g) * D ** 1.5) == pytest.approx(1.343, abs=1e-3)
    assert Q / (math.sqrt(g) * (D - 1.5 * d) ** 1.5) == pytest.approx(1.510, abs=1e-3)


@pytest.mark.parametrize("theta", [30.0, 45.0, 60.0])
def test_stagnant_angle_of_a_zone_drawn_by_hand(theta):
    # a silo of W = 100 mm, D = 20 mm on 0.5 mm cells; the grains are still below the line
    # y = (x - D/2) tan(theta) from the orifice's edge, and move at 1 m/s above it
    s = silo.Silo(D=0.02, W=0.1, Hf=0.15, d=1e-3, dx=5e-4, dz=5e-4, g=9.81, T=1.0)
    xs = np.arange(0, 0.05, 5e-4) + 2.5e-4
    ys = np.arange(0, 0.15, 5e-4) + 2.5e-4
    X, Y = np.meshgrid(xs, ys, indexing="ij")
    C = np.vstack([X.ravel(), Y.ravel(), np.zeros(X.size)])
    still = C[1] < (C[0] - s.D / 2) * math.tan(math.radians(theta))
    speed = np.where(still, 0.0, 1.0)
    angle = silo.stagnant_angle(C, speed, np.ones(C.shape[1]), s, threshold=1e-3)
    assert angle == pytest.approx(theta, abs=1.0)
    # nothing still: no angle
    assert math.isnan(silo.stagnant_angle(C, np.ones(C.shape[1]), np.ones(C.shape[1]), s, 1e-3))
