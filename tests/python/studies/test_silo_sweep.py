"""ektfoam silo-sweep's pieces (ektfoam.studies.silo_sweep) on numbers worked out by hand."""
from __future__ import annotations

import math

import numpy as np
import pytest

from ektfoam.errors import CommandError
from ektfoam.studies import silo_sweep as ss

G, D_GRAIN = 9.81, 1e-3


def _beverloo(D, C, k):
    return C * math.sqrt(G) * ((np.asarray(D, float) - k) * D_GRAIN) ** 1.5


@pytest.mark.filterwarnings("ignore:Covariance of the parameters could not be estimated")  # exact data
def test_the_fit_recovers_beverloo_constants():
    D = np.array([10.0, 14, 20, 30])
    fit = ss.fit_beverloo(D, _beverloo(D, 0.7, 1.4), D_GRAIN, G)
    assert pytest.approx(0.7, rel=1e-6) == fit.C
    assert fit.k == pytest.approx(1.4, rel=1e-5)
    assert fit.max_residual < 1e-8
    # a pure D^(3/2): k = 0, exponent 3/2 exactly, and forcing k = 1.5 misfits the small orifice
    pure = ss.fit_beverloo(D, _beverloo(D, 1.3, 0.0), D_GRAIN, G)
    assert abs(pure.k) < 1e-6 and pure.exponent_k0 == pytest.approx(1.5, abs=1e-9)
    assert pure.max_residual_k15 > 0.05


def test_the_fit_needs_three_orifices():
    with pytest.raises(ValueError, match="at least 3"):
        ss.fit_beverloo(np.array([10.0, 20]), np.array([1e-3, 3e-3]), D_GRAIN, G)


@pytest.mark.parametrize("orifice, size, cells", [(20, 2, 10), (12, 2, 6), (28, 2, 14), (16, 1, 16)])
def test_cells_keep_the_cell_size(orifice, size, cells):
    assert ss.cells_for(orifice, size) == cells


@pytest.mark.parametrize("orifice, size", [(13, 2), (10, 2), (20, 3), (2, 2)])
def test_cells_that_cannot_be_even_are_refused(orifice, size):
    with pytest.raises(CommandError, match="even integer"):
        ss.cells_for(orifice, size)


def test_table_shows_each_orifice_and_the_fit():
    runs = [ss.SiloRun(D, ss.cells_for(D, 2), f"D{D:g}", 0, 60.0, rate=float(_beverloo(D, 1.36, 0.2)),
                       unsteadiness=0.001, passed=True, g=G, d=D_GRAIN) for D in (12.0, 16, 20, 28)]
    fit = ss.fit_beverloo(np.array([r.orifice for r in runs]), np.array([r.rate for r in runs]), D_GRAIN, G)
    text = ss.table(runs, fit)
    assert text.count("| pass |") == 4
    assert "C = 1.36" in text and "k = 0.2" in text


def test_the_command_refuses_what_it_cannot_run(tmp_path):
    import argparse

    parser = argparse.ArgumentParser()
    ss.add_arguments(parser)
    with pytest.raises(CommandError, match="not a silo case"):
        ss.run(parser.parse_args([str(tmp_path)]))
    case = tmp_path / "silo"
    (case / "constant").mkdir(parents=True)
    (case / "constant" / "siloParameters").write_text("orifice 20;\n")
    for argv, words in ((["--orifice", "4", "20"], ">= 5 grain diameters"),
                        (["--orifice", "20", "20", "12"], "each orifice once"),
                        (["--cell-size", "0"], "must be > 0"),
                        (["--jobs", "0"], "at least 1"),
                        (["--orifice", "14"], "even integer")):
        with pytest.raises(CommandError, match=words):
            ss.run(parser.parse_args([str(case), "--output", str(tmp_path / "out"), *argv]))
    assert not (tmp_path / "out").exists()   # nothing started
