"""Well-posedness (Barker et al. 2015) of the EKT curve and the C1 Barker-Gray (2017) branch.

The ill-posed boundaries are checked against an independent evaluation: the 50-digit mpmath
re-implementation of the paper (test_model_mpmath.Reference), with n = d ln mu / d ln I from
``mpmath.diff`` and the root of C found by ``mpmath.findroot``. The regularised branch is checked
against its formula rebuilt here from the reference's mu and n at the join.
"""
from __future__ import annotations

import math
import sys
from pathlib import Path

import mpmath as mp
import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from ektfoam import EKT
from ektfoam.laws import JopForterrePouliquen
from ektfoam.wellposedness import criterion, ill_posed_ranges, regularisation, well_posedness

sys.path.insert(0, str(Path(__file__).resolve().parent))
from test_model_mpmath import Reference  # noqa: E402

D = mp.mpf


def ref_C(ref: Reference, t):
    """(C, n, mu, I) at gap x = e^t from the reference, n by mpmath.diff."""
    mu = lambda tt: ref.shear(mp.exp(tt))[1]  # noqa: E731
    lnI = lambda tt: mp.log(ref.shear(mp.exp(tt))[0])  # noqa: E731
    n = mp.diff(mu, t) / mp.diff(lnI, t) / mu(t)
    m = mu(t)
    return 4 * n**2 - 4 * n + m**2 * (1 - n / 2) ** 2, n, m, mp.exp(lnI(t))


@pytest.fixture(scope="module", params=[0.0, 0.5, 1.0], ids=lambda v: f"mu_p={v}")
def case(request):
    mu_p = request.param
    with mp.workdps(50):
        ref = Reference(0.7, mu_p)
        # C > 0 near nu_s (x -> 0), C < 0 in the middle: bracket in t = ln x, then findroot
        t_hi = mp.log(ref.nus - D("0.55"))
        t_lo = mp.log(D(10) ** -12)
        t = mp.findroot(lambda tt: ref_C(ref, tt)[0], (t_lo, t_hi), solver="illinois", tol=D(10) ** -40)
        I_N = ref_C(ref, t)[3]
        I_49 = ref.shear(ref.nus - D("0.49"))[0]
    return EKT(0.7, mu_p), ref, float(I_N), float(I_49)


def test_ill_posed_bounds_match_mpmath(case):
    model, _, I_N, I_49 = case
    bands = ill_posed_ranges(model)
    assert len(bands) == 2
    (a0, b0), (a1, b1) = bands
    assert a0 == 1e-12 and b1 == model.I_dense
    assert b0 == pytest.approx(I_N, rel=1e-12)
    assert a1 == pytest.approx(I_49, rel=1e-13)


def test_the_seed_notes_orders_of_magnitude():
    """NOTES.md: ill-posed below I ~ 1e-3 (mu_p = 0) and ~ 0.05 (mu_p = 0.5) at e_n = 0.7."""
    assert 0.9e-3 < ill_posed_ranges(EKT(0.7, 0.0))[0][1] < 1.1e-3
    assert 0.045 < ill_posed_ranges(EKT(0.7, 0.5))[0][1] < 0.06


@pytest.mark.parametrize("I", [1e-8, 1e-3, 0.03, 0.2, 0.6])
def test_C_and_n_match_mpmath(case, I):
    model, ref, _, _ = case
    with mp.workdps(50):
        x = ref.solve(I)
        C, n, _, _ = ref_C(ref, mp.log(x))
    wp = well_posedness(model, I)
    assert float(wp.n) == pytest.approx(float(n), rel=1e-10, abs=1e-20)
    assert float(wp.C) == pytest.approx(float(C), rel=1e-10, abs=1e-14)


def test_limits_of_C():
    m = EKT(0.7, 0.5)
    assert well_posedness(m, 0.0).C == m.mu_s**2  # n = 0: C = mu^2
    assert well_posedness(m, 0.0).n == 0.0
    I = np.geomspace(m.I_freeze * (1 + 1e-9), 1e3, 20)
    assert np.all(well_posedness(m, I).C == m.mu_inf**2)
    # at the kink both one-sided values
    assert well_posedness(m, m.I_freeze, side="above").C == m.mu_inf**2
    assert well_posedness(m, m.I_freeze, side="below").C < 0


def test_criterion_formula():
    assert criterion(0.5, 0.2) == pytest.approx(4 * 0.04 - 0.8 + 0.25 * 0.81, rel=1e-15)
    # the JFP law, generic curve path
    law = JopForterrePouliquen(0.38, 0.64, 0.279)
    wp = well_posedness(law, 0.279)
    n = (0.26 / 4) / 0.51
    assert float(wp.n) == pytest.approx(n, rel=1e-14)
    assert float(wp.C) == pytest.approx(4 * n * n - 4 * n + 0.51**2 * (1 - n / 2) ** 2, rel=1e-14)


def test_ranges_are_consistent_with_sampled_C():
    m = EKT(0.7, 0.1)
    bands = ill_posed_ranges(m, 1e-10, 5.0, per_decade=16)
    I = np.geomspace(1e-10, 5.0, 5001)
    C = well_posedness(m, I).C
    inside = np.zeros_like(I, dtype=bool)
    for a, b in bands:
        inside |= (I >= a) & (I <= b)
    assert np.all(C[inside & ~np.isclose(I, m.I_freeze, rtol=1e-12)] >= -1e-12)
    assert np.all(C[~inside] <= 1e-12)
    assert bands[-1][1] == 5.0


@pytest.mark.parametrize(
    "args, name",
    [((0.0, 1.0), "I_min"), ((1e-3, 1e-4), "I_max"), ((np.nan, 1.0), "I_min"), ((1e-3, np.inf), "I_max"),
     (("a", 1.0), "I_min"), ((1e-3, True), "I_max")],
)
def test_ranges_reject(args, name):
    with pytest.raises(ValueError, match=name):
        ill_posed_ranges(EKT(0.7, 0.5), *args)


def test_ranges_reject_bad_density():
    with pytest.raises(ValueError, match="per_decade"):
        ill_posed_ranges(EKT(0.7, 0.5), per_decade=2)


# ------------------------------------------------------------------ regularised curve
@pytest.mark.parametrize("mu_p", [0.0, 0.5])
def test_regularised_branch_rebuilt_from_the_reference(mu_p):
    """alpha = mu_j^2/(2 n_j), A = I_j exp(1/(2 n_j)) with mu_j, n_j from the mpmath reference."""
    m = EKT(0.7, mu_p)
    reg = regularisation(m)
    with mp.workdps(50):
        ref = Reference(0.7, mu_p)
        x = ref.solve(reg.I_join)
        C, n, mu, _ = ref_C(ref, mp.log(x))
        alpha = mu**2 / (2 * n)
        A = D(reg.I_join) * mp.exp(1 / (2 * n))
        for I in (D(0), D(10) ** -300, D(10) ** -12, D(10) ** -6, D(reg.I_join) * D("0.999")):
            want = D(0) if I == 0 else mp.sqrt(alpha / mp.log(A / I))
            assert float(reg.mu(float(I))) == pytest.approx(float(want), rel=1e-11, abs=1e-300)
    assert reg.alpha == pytest.approx(float(alpha), rel=1e-11)
    assert reg.alpha == pytest.approx(1.9, rel=1e-12)  # the default: Barker & Gray's alpha
    assert float(C) <= 0.0 and reg.C_join <= 0.0
    assert reg.I_neutral <= reg.I_join < m.I_freeze


@pytest.mark.parametrize("mu_p", [0.0, 0.1, 0.5, 2.0])
def test_regularised_curve_is_well_posed_and_C1(mu_p):
    m = EKT(0.7, mu_p)
    reg = regularisation(m)
    I = np.concatenate([[0.0], np.geomspace(1e-300, m.I_freeze, 20000)])
    C = np.asarray(reg.well_posedness(I).C)
    assert np.all(C <= 1e-15)
    low = I[(I > 0) & (I < reg.I_join)]
    # branch margin: C/mu^2 <= max(1 - 2/alpha, C_join/mu_j^2) < 0 (convexity in mu^2)
    bound = max(1 - 2 / reg.alpha, reg.C_join / reg.mu_join**2)
    assert np.all(np.asarray(reg.well_posedness(low).C) / np.asarray(reg.mu(low)) ** 2 <= bound + 1e-12)
    # C1 at the join (value and d/d ln I, from both sides)
    Ij = reg.I_join
    below, above = Ij * (1 - 1e-10), Ij * (1 + 1e-10)
    assert reg.mu(below) == pytest.approx(float(m.mu(Ij)), rel=1e-9)
    assert reg.mu(above) == pytest.approx(float(m.mu(Ij)), rel=1e-9)
    assert reg.dmu_dlnI(below) == pytest.approx(float(m.dmu_dlnI(Ij)), rel=1e-8)
    assert reg.dmu_dlnI(above) == pytest.approx(float(m.dmu_dlnI(Ij)), rel=1e-8)
    # increasing, 0 at 0, below mu_s under I_below_mu_s
    mu = np.asarray(reg.mu(I))
    assert mu[0] == 0.0 and np.all(np.diff(mu) >= 0)
    assert reg.mu(reg.I_below_mu_s) == pytest.approx(m.mu_s, rel=1e-13)
    # identical to EKT above the join
    hi = np.geomspace(Ij, 10, 50)
    assert np.all(reg.mu(hi) == m.mu(hi))


def test_regularised_derivative_against_differences():
    reg = regularisation(EKT(0.7, 0.5))
    s = np.log(np.geomspace(1e-12, reg.I_join * 0.9, 30))
    h = 1e-4
    d = (reg.mu(np.exp(s + h)) - reg.mu(np.exp(s - h))) / (2 * h)
    assert np.allclose(reg.dmu_dlnI(np.exp(s)), d, rtol=1e-7, atol=0)


def test_regularisation_options_and_errors():
    m = EKT(0.7, 0.5)
    reg = regularisation(m)
    assert regularisation(m) is reg  # cached default
    r2 = regularisation(m, I_join=0.1)
    assert r2.I_join == 0.1 and r2.alpha < reg.alpha
    r3 = regularisation(m, alpha=1.5)
    assert r3.alpha == pytest.approx(1.5, rel=1e-12) and r3.I_join > reg.I_join
    with pytest.raises(ValueError, match="I_join"):
        regularisation(m, I_join=1e-3)  # inside the ill-posed band
    with pytest.raises(ValueError, match="I_join"):
        regularisation(m, I_join=0.95)  # above I_freeze
    with pytest.raises(ValueError, match="alpha"):
        regularisation(m, alpha=2.5)
    with pytest.raises(ValueError, match="not both"):
        regularisation(m, I_join=0.1, alpha=1.5)
    with pytest.raises(ValueError, match="I"):
        reg.mu(-1.0)


def _legal(en: float, mp_: float) -> bool:
    e = en - 1.5 * mp_ * math.exp(-3 * mp_)
    return 1e-3 < e < 1.0 - 1e-9


@settings(max_examples=25, deadline=None)
@given(en=st.floats(min_value=0.05, max_value=1.0), mu_p=st.floats(min_value=0.0, max_value=3.0))
def test_property_low_band_then_well_posed(en, mu_p):
    """For every legal material: ill-posed from I -> 0 up to I_N, C changes sign there, the branch is well posed."""
    assume(_legal(en, mu_p))
    m = EKT(en, mu_p)
    bands = ill_posed_ranges(m, 1e-12, m.I_freeze)
    assert bands[0][0] == 1e-12
    I_N = bands[0][1]
    assert well_posedness(m, I_N * (1 - 1e-8)).C > 0 > well_posedness(m, I_N * (1 + 1e-8)).C
    reg = regularisation(m)
    I = np.geomspace(1e-200, reg.I_join, 400)
    assert np.all(np.asarray(reg.well_posedness(I).C) <= 1e-15)
    assert 0 < reg.alpha < 2
