"""`ektfoam advise` on a free-surface case (issue 23, deliverable 5): the facts of the measured
scenes (python/src/ektfoam/non_local/scenes.json, each figure a run named there and tabled in
docs/non-local.md), checked here against those figures recomputed by hand. No OpenFOAM needed;
the whole command on a finished collapse is tests/openfoam/test_advise.py.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from ektfoam import advise as adv
from ektfoam.non_local.trade import TOLERANCES

SCENES = json.loads((Path(adv.__file__).parent / "non_local" / "scenes.json").read_text())


def test_the_scene_figures_are_the_tutorials_tables():
    """The runouts and heights are those of tutorials/nonLocal/columnCollapse/README.md."""
    readme = (Path(__file__).resolve().parents[2] / "tutorials" / "nonLocal" / "columnCollapse" / "README.md").read_text()
    c = SCENES["columnCollapse"]
    for n, rn, rl, hn, hl in zip(c["cells"], c["runout_nonlocal"], c["runout_local"], c["height_nonlocal"], c["height_local"]):
        row = next(line for line in readme.splitlines() if line.startswith(f"| {n} "))
        assert f"{rn:.3f} ({rl:.3f})" in row and f"{hn:.3f} ({hl:.3f})" in row, row


def test_slope_inside_the_steady_window_needs_the_non_local_model_at_any_tolerance():
    for tol in TOLERANCES:
        facts = adv.free_surface_facts(23.0, "finite", 10.0, tol)
        assert len(facts) == 1 and facts[0][0] is False
        assert "a local layer never stops" in facts[0][1] and "23 deg" in facts[0][1]


def test_collapse_sized_scene_against_the_measured_runout_change():
    """1.609/1.825 - 1 = -11.8 % at 24 cells and 1.672/1.848 - 1 = -9.5 % at 32: the worse of the
    two finer meshes, 11.8 %, is beyond every trade tolerance (1, 5, 10 %), so a scene as deep as
    the collapse's deposit (24.4 d) or up to twice it needs the non-local model; deeper, the
    scenes cannot tell. Without a slope (theta None) and below atan(mu_s) the collapse applies."""
    assert 1.609 / 1.825 - 1 == pytest.approx(-0.1184, abs=5e-5)
    for theta, status in ((None, None), (20.0, "stops")):
        for tol in TOLERANCES:
            ok, text = adv.free_surface_facts(theta, status, 24.4, tol)[0]
            assert ok is False and "beyond" in text and "11.8 %" in text
        ok, text = adv.free_surface_facts(theta, status, 48.8, 0.1)[0]
        assert ok is False
        ok, text = adv.free_surface_facts(theta, status, 60.0, 0.1)[0]
        assert ok is None and "cannot tell" in text and "measured at 24.4 d" in text
