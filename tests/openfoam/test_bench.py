"""The trade study measures what it claims: its error for a law equals that law's own
departure from EKT at the run's I (plane shear is uniform, so the solver adds nothing)."""
from __future__ import annotations

import math

import pytest

from ektfoam.studies.bench import Variant, run_variant, variants
from ektfoam.model import EKT
from ektfoam.validation.plane_shear import read_setup


def test_bench_errors_are_the_laws_own(openfoam, repo_root, tmp_path):
    vs = {v.name: v for v in variants(quick=True) if v.case == "planeShear"}
    direct = run_variant(vs["EKTdirect"], repo_root, tmp_path)
    jop = run_variant(vs["JFP fit [1e-3, 1]"], repo_root, tmp_path)
    assert direct.ok and jop.ok
    assert direct.error < 1e-6
    assert direct.solver_s > 0 and direct.wall_s >= direct.solver_s
    # the closed form's error at the run's I, evaluated here from its fitted parameters
    case = tmp_path / "planeShear-law-JFP_fit_[1e-3,_1]"
    st = read_setup(case)
    I = st.U_w / st.H * st.d / math.sqrt(st.rho * st.p_kinematic / st.rho_p)
    c = vs["JFP fit [1e-3, 1]"].coeffs
    mu_jop = c["mu_s"] + (c["mu_2"] - c["mu_s"]) / (1 + c["I_0"] / I)
    expected = abs(mu_jop / EKT(0.7, 0.5).mu(I) - 1)
    assert jop.error == pytest.approx(expected, rel=1e-3, abs=1e-7)
    assert jop.error > 100 * direct.error
