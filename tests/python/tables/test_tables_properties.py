"""Property-based tests of the tables over the legal parameter space (hypothesis)."""
from __future__ import annotations

import math

import numpy as np
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from ektfoam.model import EKT
from ektfoam.tables import build_ekt_table, read_table, write_table

materials = st.tuples(st.floats(0.2, 1.0), st.floats(0.0, 2.0)).filter(
    lambda p: 0.0 < p[0] - 1.5 * p[1] * math.exp(-3 * p[1]) < 1.0
)


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(material=materials, log_tol=st.floats(-8, -4), lo=st.floats(-10, -3), span=st.floats(0.5, 10))
def test_table_meets_its_certificate_anywhere(material, log_tol, lo, span):
    e_n, mu_p = material
    tol = 10.0 ** log_tol
    I_min, I_max = 10.0 ** lo, min(10.0 ** (lo + span), 50.0)
    assume(I_max > 2 * I_min)
    m = EKT(e_n, mu_p)
    t = build_ekt_table(m, tol, I_min, I_max)
    rng = np.random.default_rng(0)
    I = np.exp(rng.uniform(math.log(I_min), math.log(I_max), 2000))
    mu, al = t.mu(I), t.volume_fraction(I)
    assert np.all(np.isfinite(mu)) and np.all(np.isfinite(al))
    assert np.max(np.abs(mu / m.mu(I) - 1)) <= tol
    assert np.max(np.abs(al / m.volume_fraction(I) - 1)) <= tol
    # monotone where the theory is: mu non-decreasing, alpha decreasing in I
    Is = np.sort(np.concatenate([[0.0], I, [1e3 * I_max]]))
    assert np.all(np.diff(t.mu(Is)) >= -tol * m.mu_inf)
    assert np.all(np.diff(t.volume_fraction(Is)) <= tol)


@settings(max_examples=10, deadline=None)
@given(material=materials)
def test_file_round_trip_any_material(tmp_path_factory, material):
    e_n, mu_p = material
    t = build_ekt_table(EKT(e_n, mu_p), 1e-6)
    path = tmp_path_factory.mktemp("t") / "ektTable"
    write_table(t, path)
    back = read_table(path, expect={"e_n": e_n, "mu_p": mu_p})
    I = np.geomspace(1e-9, 20, 300)
    assert np.array_equal(t.mu(I), back.mu(I))
    assert np.array_equal(t.volume_fraction(I), back.volume_fraction(I))


def test_regression_mu_not_above_mu_inf_at_the_freezing_point():
    """e_n 0.5, mu_p 0.125 (found by hypothesis): nu one rounding above 0.49 gave B < 1 and
    mu = mu_inf (1 + eps) at I_freeze, so the table's segment above I_freeze decreased by an ulp."""
    m = EKT(0.5, 0.125)
    I = m.I_freeze * (1 + np.linspace(-1e-12, 1e-12, 201))
    assert np.all(np.asarray(m.mu(I)) <= m.mu_inf)
    build_ekt_table(m, 1e-6)  # used to raise TableError (mu decreases between nodes 0 and 1)


def test_regression_certificate_holds_between_check_points():
    """e_n 0.21875, mu_p 0 at 1e-5 (found by hypothesis): accepted at exactly tol on the check
    grid, the table reached 1.0036 tol between its points; the builder keeps 10 % headroom."""
    m = EKT(0.21875, 0.0)
    t = build_ekt_table(m, 1e-5, 1e-6, 2.0)
    I = np.geomspace(1e-6, 2.0, 200_001)
    assert np.max(np.abs(t.mu(I) / m.mu(I) - 1)) <= 1e-5
    assert np.max(np.abs(t.volume_fraction(I) / m.volume_fraction(I) - 1)) <= 1e-5
