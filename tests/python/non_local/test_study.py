"""The non-local study at a small size (the full one: ektfoam nonlocal-study --output docs)."""
from __future__ import annotations

import math

import numpy as np

from ektfoam.non_local import Grains, JohnsonJackson
from ektfoam.studies.non_local import _base_map, _flow_rule, _hstop_curve, print_tables


def test_small_study(capsys) -> None:
    g = Grains(0.7, 0.5, 1e-3, 2500.0)
    base = JohnsonJackson(1.0, 0.7)
    curve = _hstop_curve(g, base, 8)
    assert np.all(np.diff(curve["h_stop_d"]) < 0)
    assert curve["fit"]["rms_log_error"] < 0.1  # Pouliquen's form describes the EKT curve
    fr = _flow_rule(g, base, [24.0, 28.0], [2.0, 5.0])
    assert len(fr["points"]) == 4 and not fr["failed"]
    for p in fr["points"]:
        # the local model (no h_stop) overestimates the mean velocity of a thin layer
        assert p["Fr_local"] > p["Fr"] > 0
    assert 0.02 < fr["beta_origin"] < 0.5
    bm = _base_map(g, 25.0, 4)
    a, b = bm["checks"]
    assert a["status"] == "finite" and not a["solver_flows"]  # drains: no flow below h_stop
    assert b["status"] == "none" and b["solver_flows"]  # feeds: flows 0.3 d deep
    data = {"materials": {"ekt07": {"label": "x", "hstop": {**curve}, "flow_rule": fr}}, "base_map": bm}
    print_tables(data)
    assert "beta" in capsys.readouterr().out
    assert math.isfinite(curve["theta_2"])
