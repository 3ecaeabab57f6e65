"""The C++ well-posed low-I treatment (``lowIRegularisation BarkerGray``) and the ill-posedness
diagnostic (``writeFields (illPosed wellPosednessC)``, ``ektEval -wellposedness``).

References (docs/wellposedness.md): the criterion of Barker et al. (2015),
``C = 4 n^2 - 4 n + mu^2 (1 - n/2)^2 > 0`` ill-posed with ``n = (d mu/d ln I)/mu``, and the C1
Barker & Gray (2017) branch ``mu = (alpha/(ln A - ln I))^(1/2)`` below I_join. What is checked:

- the C++ constants (neutral point I_N, I_join, alpha, ln A, ...) against the Python reference
  ``regularisation(EKT)`` (1e-10 relative) and against the values quoted in the doc;
- the C++ regularised mu and d mu/d ln I against ``RegularisedEKT`` (1e-12), and facts that need
  no reference code: the closed-form identities of the branch, a finite-difference slope, value
  and slope continuity at the join, C <= 0 everywhere below I_freeze recomputed here from the
  printed mu and d mu/d ln I with the formula typed in this file;
- the illPosed / wellPosednessC fields of a pimpleFoam run against the Python criterion, cell by
  cell, and nu of that run against the model equation with the regularised curve;
- the viscosity at rest (mu(0) = 0) is finite and positive for every regularisation;
- bad input: the laws that cannot take the branch, unknown names, alphaBG / I_join out of range.
"""
from __future__ import annotations

import math
import re
import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent / "cases"))
import granular_helpers as gh  # noqa: E402

from ektfoam.model import EKT  # noqa: E402
from ektfoam.tables import write_table  # noqa: E402
from ektfoam.wellposedness import regularisation, well_posedness  # noqa: E402

BG = "lowIRegularisation BarkerGray;"
N_CELLS = 100
DBL_MIN = 2.2250738585072014e-308  # smallest positive normal double


def criterion(mu, n):
    """Barker et al. (2015), eq. 3.9 of Barker & Gray (2017), typed here independently."""
    mu = np.asarray(mu, float)
    n = np.asarray(n, float)
    return 4 * n * n - 4 * n + mu * mu * (1 - n / 2) ** 2


def model(mu_p=0.5, e_n=0.7, law="EKTdirect", extra=BG, **kw) -> gh.Model:
    kw.setdefault("regularisation", "none")
    kw.setdefault("reg", {})
    kw.setdefault("write_fields", ())
    return gh.Model(law=law, e_n=e_n, mu_p=mu_p, extra=extra, **kw)


def wellposedness(tmp_path: Path, m: gh.Model, I, name="case"):
    """(constants, columns, rows) of ``ektEval -I ... -wellposedness``."""
    case = gh.eval_case(tmp_path / name, m)
    proc = gh.ekteval(case, "-I", gh.fmt_list(I), "-wellposedness")
    header, cols, rows = gh.parse_ekteval(proc.stdout)
    consts = {}
    for line in header:
        if line.startswith("# BarkerGray "):
            words = line.split()[2:]
            consts = {k: float(v) for k, v in zip(words[::2], words[1::2])}
    return consts, cols, rows


def derivatives(tmp_path: Path, m: gh.Model, I, name="deriv"):
    case = gh.eval_case(tmp_path / name, m)
    _, cols, rows = gh.parse_ekteval(gh.ekteval(case, "-I", gh.fmt_list(I), "-derivatives").stdout)
    return {c: rows[:, k] for k, c in enumerate(cols)}


def rel(a, b) -> float:
    a = np.asarray(a, float)
    b = np.asarray(b, float)
    assert np.all(np.isfinite(a))
    return float(np.max(np.abs(a - b) / np.maximum(np.abs(b), 1e-300)))


# --- constants ---------------------------------------------------------------------------------

MATERIALS = [(0.7, 0.0), (0.7, 0.5), (0.9, 0.2)]
#: docs/wellposedness.md (checked there against a 50-digit mpmath root of C)
DOC_I_N = {(0.7, 0.0): 9.877284e-4, (0.7, 0.5): 5.264803e-2}
DOC_I_JOIN = {(0.7, 0.0): 1.0137538888e-3, (0.7, 0.5): 5.4420042746e-2}


@pytest.mark.parametrize("e_n,mu_p", MATERIALS)
def test_constants_match_python(openfoam, tmp_path, e_n, mu_p, record_property):
    ekt = EKT(e_n, mu_p)
    reg = regularisation(ekt)
    consts, cols, _ = wellposedness(tmp_path, model(mu_p, e_n), [0.1])
    assert cols == ["I", "mu", "dmu_dlnI", "n", "C", "mu_reg", "dmu_dlnI_reg", "n_reg", "C_reg"]
    ref = {"I_neutral": reg.I_neutral, "I_join": reg.I_join, "alpha": reg.alpha, "log_A": reg.log_A,
           "mu_join": reg.mu_join, "n_join": reg.n_join, "C_join": reg.C_join, "I_freeze": ekt.I_freeze,
           "I_below_mu_s": reg.I_below_mu_s}
    errs = {k: abs(consts[k] - v) / abs(v) for k, v in ref.items()}
    record_property("rel_err", errs)
    print(f"e_n={e_n} mu_p={mu_p}: " + ", ".join(f"{k} {e:.1e}" for k, e in errs.items()))
    for k, e in errs.items():
        assert e <= 1e-10, (k, consts[k], ref[k], e)
    if (e_n, mu_p) in DOC_I_N:
        assert consts["I_neutral"] == pytest.approx(DOC_I_N[(e_n, mu_p)], rel=1e-6)
        assert consts["I_join"] == pytest.approx(DOC_I_JOIN[(e_n, mu_p)], rel=1e-9)
    # the join relations, from the printed numbers
    assert consts["alpha"] == pytest.approx(1.9, rel=1e-12)
    assert consts["alpha"] == pytest.approx(consts["mu_join"] ** 2 / (2 * consts["n_join"]), rel=1e-14)
    assert consts["log_A"] == pytest.approx(math.log(consts["I_join"]) + 1 / (2 * consts["n_join"]), rel=1e-14)
    assert consts["I_neutral"] < consts["I_join"] < 1.05 * consts["I_neutral"]  # 2-4 % above I_N


@pytest.mark.parametrize("mu_p", [0.0, 0.5])
def test_neutral_point_is_the_sign_change_of_C(openfoam, tmp_path, mu_p):
    """Around the C++ I_N the unregularised C (formula here, from the printed mu and slope) changes
    sign: > 0 just below, <= 0 at and above; the regularised C is <= 0 on both sides."""
    consts, _, _ = wellposedness(tmp_path, model(mu_p), [0.1], name="c")
    In = consts["I_neutral"]
    I = In * np.array([1 - 1e-6, 1 - 1e-9, 1.0, 1 + 1e-9, 1 + 1e-6])
    _, _, rows = wellposedness(tmp_path, model(mu_p), I)
    C = criterion(rows[:, 1], rows[:, 2] / rows[:, 1])
    assert np.all(C[:2] > 0) and np.all(C[2:] <= 0), C
    assert np.all(criterion(rows[:, 5], rows[:, 6] / rows[:, 5]) <= 0)


# --- the regularised curve -------------------------------------------------------------------

def grid(ekt: EKT, reg) -> np.ndarray:
    I = np.geomspace(1e-12, ekt.I_freeze * (1 - 1e-9), 300)
    near = reg.I_join * np.array([1 - 1e-6, 1 - 1e-12, 1 + 1e-12, 1 + 1e-6])
    return np.sort(np.concatenate([I, near, [reg.I_neutral, 0.5 * reg.I_join, 2 * reg.I_join]]))


@pytest.mark.parametrize("mu_p", [0.0, 0.5])
def test_regularised_mu_matches_python(openfoam, tmp_path, mu_p, record_property):
    ekt = EKT(0.7, mu_p)
    reg = regularisation(ekt)
    I = np.concatenate([[0.0], grid(ekt, reg)])
    d = derivatives(tmp_path, model(mu_p), I)
    np.testing.assert_array_equal(d["I"], I)
    assert d["mu"][0] == 0 and d["dmu_dlnI"][0] == 0  # mu(0) = 0 on the branch
    e_mu = rel(d["mu"][1:], reg.mu(I[1:]))
    e_dmu = rel(d["dmu_dlnI"][1:], reg.dmu_dlnI(I[1:]))
    # volume fraction and correlation length: those of EKT, unchanged by the branch
    e_alpha = rel(d["alpha"][1:], ekt.volume_fraction(I[1:]))
    e_L = rel(d["L"][1:], ekt.correlation_length(ekt.volume_fraction(I[1:])))
    record_property("rel_err", {"mu": e_mu, "dmu_dlnI": e_dmu, "alpha": e_alpha, "L": e_L})
    print(f"mu_p={mu_p}: mu {e_mu:.1e}, dmu_dlnI {e_dmu:.1e}, alpha {e_alpha:.1e}, L {e_L:.1e}")
    assert e_mu <= 1e-12 and e_dmu <= 1e-12
    assert e_alpha <= 1e-10 and e_L <= 1e-10


@pytest.mark.parametrize("mu_p", [0.0, 0.5])
def test_branch_identities_and_finite_difference_slope(openfoam, tmp_path, mu_p):
    """No reference code: mu^2 (ln A - ln I) = alpha and dmu/dlnI = mu^3/(2 alpha) on the branch,
    the slope equals a central difference of the printed mu, and mu is increasing."""
    consts, _, _ = wellposedness(tmp_path, model(mu_p), [0.1], name="c")
    Ij, alpha, logA = consts["I_join"], consts["alpha"], consts["log_A"]
    Ib = np.geomspace(1e-12, 0.9 * Ij, 40)
    h = 1e-5
    I = np.concatenate([Ib, Ib * math.exp(h), Ib * math.exp(-h)])
    d = derivatives(tmp_path, model(mu_p), I)
    mu, dmu = d["mu"][:40], d["dmu_dlnI"][:40]
    assert rel(mu**2 * (logA - np.log(Ib)), np.full(40, alpha)) <= 1e-13
    assert rel(dmu, mu**3 / (2 * alpha)) <= 1e-13
    fd = (d["mu"][40:80] - d["mu"][80:]) / (2 * h)
    assert rel(fd, dmu) <= 1e-7
    assert np.all(np.diff(mu) > 0)


@pytest.mark.parametrize("mu_p", [0.0, 0.5])
def test_continuity_at_the_join(openfoam, tmp_path, mu_p):
    consts, _, _ = wellposedness(tmp_path, model(mu_p), [0.1], name="c")
    Ij = consts["I_join"]
    eps = 1e-9
    I = np.array([Ij * (1 - eps), Ij, Ij * (1 + eps)])
    d = derivatives(tmp_path, model(mu_p), I)
    mu, dmu = d["mu"], d["dmu_dlnI"]
    # value: both sides within the change over a 2e-9 step (n_j 2e-9 relative)
    assert abs(mu[0] - mu[2]) / mu[1] <= 3 * consts["n_join"] * eps
    assert mu[1] == pytest.approx(consts["mu_join"], rel=1e-15)
    # slope: the branch side equals EKT's (C1); a C0 join would jump by O(1) relative
    assert abs(dmu[0] - dmu[2]) / dmu[1] <= 1e-6
    assert dmu[1] == pytest.approx(consts["mu_join"] * consts["n_join"], rel=1e-14)
    # the branch value at I_join from the closed form equals the EKT value
    branch = math.sqrt(consts["alpha"] / (consts["log_A"] - math.log(Ij)))
    assert branch == pytest.approx(consts["mu_join"], rel=1e-14)


@pytest.mark.parametrize("e_n,mu_p", MATERIALS)
def test_regularised_curve_is_well_posed_below_I_freeze(openfoam, tmp_path, e_n, mu_p, record_property):
    """C <= 0 of the regularised curve at 500 I in [1e-12, I_freeze), C computed here from the
    printed mu and d mu/d ln I; the unregularised curve is ill-posed exactly below I_N; above
    I_freeze both have n = 0, C = mu_inf^2 > 0 (not changed by the branch)."""
    ekt = EKT(e_n, mu_p)
    I = np.concatenate([np.geomspace(1e-12, ekt.I_freeze * (1 - 1e-9), 500), [ekt.I_freeze * 1.01, 1.0, 1.2]])
    consts, cols, rows = wellposedness(tmp_path, model(mu_p, e_n), I)
    c = {name: rows[:, k] for k, name in enumerate(cols)}
    C_raw = criterion(c["mu"], c["dmu_dlnI"] / c["mu"])
    C_reg = criterion(c["mu_reg"], c["dmu_dlnI_reg"] / c["mu_reg"])
    below = I < ekt.I_freeze
    record_property("max_C_reg_below_I_freeze", float(C_reg[below].max()))
    assert np.all(C_reg[below] <= 0), float(C_reg[below].max())
    # on the branch C/mu^2 <= max(1 - 2/alpha, C_join/mu_j^2) < 0 (docs/wellposedness.md)
    on = I < consts["I_join"]
    bound = max(1 - 2 / consts["alpha"], consts["C_join"] / consts["mu_join"] ** 2)
    assert np.all(C_reg[on] / c["mu_reg"][on] ** 2 <= bound * (1 - 1e-12))
    np.testing.assert_array_equal(C_raw[below] > 0, I[below] < consts["I_neutral"])
    assert np.all(C_raw[~below] > 0) and np.all(C_reg[~below] > 0)
    assert rel(C_raw[~below], np.full((~below).sum(), ekt.mu_inf ** 2)) <= 1e-13
    # the printed n and C columns are this formula (the illPosed field uses the same C++ code)
    assert rel(c["n"], c["dmu_dlnI"] / c["mu"]) <= 1e-15
    np.testing.assert_allclose(c["C"], C_raw, rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(c["C_reg"], C_reg, rtol=1e-12, atol=1e-15)


def test_effect_on_mu_s(openfoam, tmp_path):
    """docs/wellposedness.md: mu -> 0 as I -> 0, below mu_s for I < A exp(-alpha/mu_s^2);
    0.1119 and 0.2878 at I = 1e-6, 0.1072 and 0.2274 at 1e-12 (mu_p = 0, 0.5)."""
    for mu_p, at6, at12 in [(0.0, 0.1119, 0.1072), (0.5, 0.2878, 0.2274)]:
        ekt = EKT(0.7, mu_p)
        consts, _, rows = wellposedness(tmp_path, model(mu_p), [1e-290, 1e-12, 1e-6], name=f"m{mu_p}")
        assert rows[1, 5] == pytest.approx(at12, abs=5e-5) and rows[2, 5] == pytest.approx(at6, abs=5e-5)
        assert 0 < rows[0, 5] < rows[1, 5] < rows[2, 5] < ekt.mu_s
        Ib = consts["I_below_mu_s"]
        _, _, r = wellposedness(tmp_path, model(mu_p), [Ib * 0.999, Ib * 1.001], name=f"b{mu_p}")
        assert r[0, 5] < ekt.mu_s < r[1, 5]


# --- table laws --------------------------------------------------------------------------------

def test_table_laws_take_the_same_branch(openfoam, tmp_path, record_property):
    """EKTtable and tableFile (EKT table) go through the same decorator; the join is built on the
    table's own mu and slope (C1 for the curve used), so the constants differ from the exact ones
    by the table's slope error, and the regularised curve is still well posed."""
    from ektfoam.tables import build_ekt_table

    ekt = EKT(0.7, 0.5)
    reg = regularisation(ekt)
    I = np.geomspace(1e-12, ekt.I_freeze * (1 - 1e-9), 300)
    cases = {"EKTtable": model(law="EKTtable", tolerance=1e-8)}
    table = build_ekt_table(ekt, 1e-8, 1e-8, 2.0)
    cases["tableFile"] = gh.Model(law="tableFile", regularisation="none", reg={}, write_fields=(),
                                  extra=f'file "<constant>/ektTable"; e_n 0.7; mu_p 0.5; {BG}')
    for name, m in cases.items():
        case = gh.eval_case(tmp_path / name, m)
        if name == "tableFile":
            write_table(table, case / "constant" / "ektTable")
        header, cols, rows = gh.parse_ekteval(gh.ekteval(case, "-I", gh.fmt_list(I), "-wellposedness").stdout)
        words = next(h for h in header if h.startswith("# BarkerGray")).split()[2:]
        consts = {k: float(v) for k, v in zip(words[::2], words[1::2])}
        errs = {"I_neutral": abs(consts["I_neutral"] / reg.I_neutral - 1),
                "I_join": abs(consts["I_join"] / reg.I_join - 1),
                "mu_reg": rel(rows[:, 5], reg.mu(I))}
        record_property(name, errs)
        print(name, errs)
        assert errs["I_neutral"] <= 1e-4 and errs["I_join"] <= 1e-4 and errs["mu_reg"] <= 1e-6
        assert consts["alpha"] == pytest.approx(1.9, rel=1e-12)
        assert np.all(criterion(rows[:, 5], rows[:, 6] / rows[:, 5]) <= 0)
        # C1 at the table's join: branch slope (left) = table slope (right)
        Ij = consts["I_join"]
        _, _, r = gh.parse_ekteval(gh.ekteval(case, "-I", gh.fmt_list([Ij * (1 - 1e-12), Ij]),
                                              "-wellposedness").stdout)
        assert abs(r[0, 6] / r[1, 6] - 1) <= 1e-6 and abs(r[0, 5] / r[1, 5] - 1) <= 1e-10


# --- the diagnostic field in a solver run ------------------------------------------------------

@pytest.mark.parametrize("lowI", ["none", "BarkerGray"])
def test_illposed_field_in_pimpleFoam(openfoam, tmp_path, lowI, record_property):
    """illPosed = 1 exactly where the Python criterion of the unregularised EKT curve is > 0, cell
    by cell; wellPosednessC is that C; with BarkerGray nu and muI follow the regularised curve."""
    ekt = EKT(0.7, 0.5)
    reg = regularisation(ekt)
    m = gh.Model(law="EKTdirect", mu_p=0.5, write_fields=("I", "mu", "illPosed", "wellPosednessC"),
                 reg={"nuMax": 0.05, "nuMin": 1e-5}, extra=f"lowIRegularisation {lowI};")
    case = gh.make_case(tmp_path / lowI, "cavity", m, "pimpleFoam")
    gh.run(["pimpleFoam"], case)
    gh.run(["postProcess", "-func", "grad(U)"], case, log="postProcess.grad")
    n_ill = n_well = 0
    worst_C = worst_nu = 0.0
    for t in gh.times(case)[1:]:
        I = gh.field_or_uniform(case, t, "I", N_CELLS)
        ill = gh.field_or_uniform(case, t, "illPosed", N_CELLS)
        C_of = gh.field_or_uniform(case, t, "wellPosednessC", N_CELLS)
        wp = well_posedness(ekt, I)
        C_py = np.asarray(wp.C, float)
        assert np.min(np.abs(C_py)) > 1e-10  # no cell sits on the boundary: the flag is unambiguous
        np.testing.assert_array_equal(ill, (C_py > 0).astype(float))
        worst_C = max(worst_C, float(np.max(np.abs(C_of - C_py))))
        n_ill += int(ill.sum())
        n_well += int((ill == 0).sum())
        # nu: the model equation with the curve in use
        p = gh.field_or_uniform(case, t, "p", N_CELLS)
        g = gh.strain_rate(case, t, N_CELLS)
        p_pa = m.p_pa(p, True, m.rho)
        I_py = m.inertial_number(p_pa, g)
        mu_use = np.asarray(reg.mu(I_py) if lowI == "BarkerGray" else ekt.mu(I_py), float)
        assert rel(gh.field_or_uniform(case, t, "muI", N_CELLS), mu_use) <= 1e-10
        if lowI == "BarkerGray":
            mu_use = np.maximum(mu_use, float(reg.mu(DBL_MIN)))
        nu = gh.field_or_uniform(case, t, "nu", N_CELLS)
        worst_nu = max(worst_nu, rel(nu, m.regularise(mu_use * p_pa / m.rho, g)))
    record_property("counts", {"ill": n_ill, "well": n_well, "max_abs_C_err": worst_C, "nu": worst_nu})
    print(lowI, n_ill, n_well, worst_C, worst_nu)
    assert n_ill > 20 and n_well > 20  # both sides of I_N are in the run
    assert worst_C <= 1e-12
    assert worst_nu <= 1e-8


# --- at rest -----------------------------------------------------------------------------------

@pytest.mark.parametrize("reg_name,reg", [
    ("cap", {"nuMax": 1.0, "nuMin": 1e-5}),
    ("additive", {"delta": 0.5}),
    ("Papanastasiou", {"m": 20.0}),
    ("none", {}),
])
def test_viscosity_at_rest_is_finite_and_positive(openfoam, tmp_path, reg_name, reg):
    """mu(0) = 0 on the branch: nu is formed with max(mu, mu(DBL_MIN)) (~0.05), so a cell at rest
    keeps a stress; states through the solver's kernel (ektEval -state)."""
    m = model(regularisation=reg_name, reg=reg)
    ekt_reg = regularisation(EKT(0.7, 0.5))
    mu_rest = float(ekt_reg.mu(DBL_MIN))
    assert mu_rest == pytest.approx(math.sqrt(ekt_reg.alpha / (ekt_reg.log_A - math.log(DBL_MIN))), rel=1e-14)
    p = np.array([1500.0, 1500.0, -10.0, 0.0, 1e6, 20.0])
    g = np.array([0.0, 1e-200, 0.0, 0.0, 0.0, 3.0])
    case = gh.eval_case(tmp_path / "case", m)
    args = "(" + " ".join(f"({float(a)!r} {float(b)!r})" for a, b in zip(p, g)) + ")"
    _, cols, rows = gh.parse_ekteval(gh.ekteval(case, "-state", args).stdout)
    assert cols == ["p", "gammaDot", "I", "mu", "alpha", "nu"]
    assert np.all(np.isfinite(rows))
    nu = rows[:, -1]
    assert np.all(nu > 0)
    assert np.all(rows[g == 0, 3] == 0)  # the curve itself: mu(0) = 0
    p_pa = m.p_pa(p, False, m.rho)
    I = m.inertial_number(p_pa, g)
    mu_use = np.maximum(np.asarray(ekt_reg.mu(I), float), mu_rest)
    assert rel(nu, m.regularise(mu_use * p_pa / m.rho, g)) <= 1e-12
    if reg_name == "additive":
        assert nu[0] == pytest.approx(mu_rest * 1500.0 / 1500.0 / 0.5, rel=1e-14)


# --- ektEval without the branch ----------------------------------------------------------------

def test_wellposedness_columns_without_branch(openfoam, tmp_path):
    """lowIRegularisation none (default): only the unregularised columns; the Jop et al. law too
    (any curve with mu(0) > 0 has C -> mu(0)^2 as I -> 0)."""
    _, cols, rows = wellposedness(tmp_path, model(extra=""), [0.0, 0.01, 0.1], name="ekt")
    assert cols == ["I", "mu", "dmu_dlnI", "n", "C"]
    assert rows[0, 4] == pytest.approx(EKT(0.7, 0.5).mu_s ** 2, rel=1e-14)
    assert rows[1, 4] > 0 and rows[2, 4] < 0
    jop = gh.Model(law="JopForterrePouliquen", jop=(0.38, 0.64, 0.279), regularisation="none", reg={},
                   write_fields=("illPosed",))
    _, cols, rows = wellposedness(tmp_path, jop, [0.0, 1e-3], name="jop")
    assert cols == ["I", "mu", "dmu_dlnI", "n", "C"]
    assert rows[0, 4] == pytest.approx(0.38**2, rel=1e-14)
    assert rows[1, 4] == pytest.approx(float(criterion(rows[1, 1], rows[1, 2] / rows[1, 1])), rel=1e-13)


# --- bad input -----------------------------------------------------------------------------------

def _fails(tmp_path: Path, m: gh.Model, name: str, table=None) -> str:
    case = gh.eval_case(tmp_path / name, m)
    if table is not None:
        write_table(table, case / "constant" / "ektTable")
    proc = gh.ekteval(case, check=False)
    out = proc.stdout + proc.stderr
    assert proc.returncode != 0, out
    return " ".join(out.split())


def test_bad_input(openfoam, tmp_path):
    from ektfoam.tables import build_user_table

    ekt = EKT(0.7, 0.5)
    reg = regularisation(ekt)
    num = lambda v: f"{v:.10g}"  # noqa: E731 - the messages print 10 digits

    Iu = np.geomspace(1e-4, 1, 30)
    user = build_user_table(Iu, 0.38 + 0.26 / (1 + 0.279 / Iu), None, tolerance=1e-6, source="jop.csv")
    m = gh.Model(law="tableFile", regularisation="none", reg={}, write_fields=(),
                 extra=f'file "<constant>/ektTable"; {BG}')
    msg = _fails(tmp_path, m, "user", table=user)
    for frag in ["'lowIRegularisation'", "BarkerGray", "user table", "EKTdirect", "EKTtable",
                 "tableFile with an EKT table", "JopForterrePouliquen"]:
        assert frag in msg, (frag, msg)

    msg = _fails(tmp_path, model(extra="lowIRegularisation BarkerGrey;"), "name")
    for frag in ["'lowIRegularisation'", "BarkerGrey", "BarkerGray", "none"]:
        assert frag in msg, (frag, msg)

    # alphaBG: legal between the EKT values of mu^2/(2 n) at I_freeze and at I_N (Python's)
    a_lo = float(reg._alpha_of(ekt.I_freeze))
    a_hi = float(reg._alpha_of(reg.I_neutral))
    assert a_hi < 2
    for bad in (2.5, 0.5 * a_lo):
        msg = _fails(tmp_path, model(extra=f"{BG} alphaBG {bad!r};"), f"a{bad}")
        assert "'alphaBG'" in msg and num(bad) in msg, msg
        legal = re.search(r"legal ([0-9.e+-]+) <= alphaBG <= ([0-9.e+-]+)", msg)
        assert legal, msg
        assert float(legal.group(1)) == pytest.approx(a_lo, rel=1e-8)
        assert float(legal.group(2)) == pytest.approx(a_hi, rel=1e-8)

    # I_join: legal [I_N, I_freeze)
    for bad in (0.5 * reg.I_neutral, 1.01 * ekt.I_freeze):
        msg = _fails(tmp_path, model(extra=f"{BG} I_join {bad!r};"), f"j{bad}")
        assert "'I_join'" in msg and num(bad) in msg, msg
        legal = re.search(r"legal ([0-9.e+-]+) <= I_join < ([0-9.e+-]+)", msg)
        assert legal, msg
        assert float(legal.group(1)) == pytest.approx(reg.I_neutral, rel=1e-9)
        assert float(legal.group(2)) == pytest.approx(ekt.I_freeze, rel=1e-9)

    msg = _fails(tmp_path, model(extra=f"{BG} I_join 0.06; alphaBG 1.9;"), "both")
    assert "'alphaBG'" in msg and "'I_join'" in msg and "exclusive" in msg, msg

    # the branch keywords without the branch are unknown keywords
    msg = _fails(tmp_path, model(extra="alphaBG 1.9;"), "nobranch")
    assert "Unknown keyword" in msg and "alphaBG" in msg and "lowIRegularisation none" in msg, msg

    # -derivatives and -wellposedness print different columns
    case = gh.eval_case(tmp_path / "opts", model())
    proc = gh.ekteval(case, "-I", "(0.1)", "-derivatives", "-wellposedness", check=False)
    assert proc.returncode != 0 and "-wellposedness" in proc.stdout + proc.stderr


def test_legal_alternatives_of_the_join(openfoam, tmp_path):
    """alphaBG and I_join select the same join as Python's regularisation(alpha=...) and
    regularisation(I_join=...), and the branch stays well posed."""
    ekt = EKT(0.7, 0.5)
    for extra, ref in [("alphaBG 1.5;", regularisation(ekt, alpha=1.5)),
                       ("I_join 0.1;", regularisation(ekt, I_join=0.1))]:
        I = np.geomspace(1e-10, 0.8, 60)
        consts, _, rows = wellposedness(tmp_path, model(extra=f"{BG} {extra}"), I, name=extra.split()[0])
        assert consts["I_join"] == pytest.approx(ref.I_join, rel=1e-10)
        assert consts["alpha"] == pytest.approx(ref.alpha, rel=1e-10)
        assert rel(rows[:, 5], ref.mu(I)) <= 1e-12
        assert np.all(criterion(rows[:, 5], rows[:, 6] / rows[:, 5]) <= 0)


# --- JopForterrePouliquen with the branch (OpenFOAM-muI's muIreg) ---------------------------------

def _jfp(I, ms, m2, I0, minf):
    I = np.asarray(I, float)
    mu = (ms * I0 + m2 * I + minf * I * I) / (I0 + I)
    dmu = I * ((m2 - ms) * I0 + minf * I * (I + 2 * I0)) / (I0 + I) ** 2
    return mu, dmu


@pytest.mark.parametrize("mu_inf", [0.0, 0.05])
def test_jop_barker_gray_c1_and_well_posed(openfoam, tmp_path, mu_inf):
    """JFP + BarkerGray: the constants against an independent root-finding here (brentq on C and
    on mu^2/(2 n) = 1.9), value and slope continuous at the join, C <= 0 from 1e-12 up to the
    end of the law's well-posed window (recomputed from the printed mu and d mu/d ln I)."""
    from scipy.optimize import brentq

    ms, m2, I0 = 0.38, 0.65, 0.3
    extra = f"{BG} mu_inf {mu_inf};"
    m = gh.Model(law="JopForterrePouliquen", jop=(ms, m2, I0), regularisation="none", reg={},
                 write_fields=(), extra=extra)
    consts, _, _ = wellposedness(tmp_path, m, [1e-3], name=f"c{mu_inf}")

    def C(lnI):
        mu, d = _jfp(math.exp(lnI), ms, m2, I0, mu_inf)
        return float(criterion(mu, d / mu))

    def ratio(lnI):
        mu, d = _jfp(math.exp(lnI), ms, m2, I0, mu_inf)
        return float(mu**3 / (2 * d)) - 1.9

    I_N = math.exp(brentq(C, math.log(1e-6), math.log(0.05), xtol=1e-15, rtol=1e-15))
    I_j = math.exp(brentq(ratio, math.log(I_N), math.log(0.05), xtol=1e-15, rtol=1e-15))
    mu_j, d_j = _jfp(I_j, ms, m2, I0, mu_inf)
    n_j = d_j / mu_j
    assert consts["I_neutral"] == pytest.approx(I_N, rel=1e-9)
    assert consts["I_join"] == pytest.approx(I_j, rel=1e-9)
    assert consts["alpha"] == pytest.approx(mu_j**2 / (2 * n_j), rel=1e-9)
    assert consts["log_A"] == pytest.approx(math.log(I_j) + 1 / (2 * n_j), rel=1e-9)

    # the end of the window: C > 0 again at high I without mu_inf; found by sampling here
    I_hi = np.geomspace(I_j, 1e3, 4001)
    mu_hi, d_hi = _jfp(I_hi, ms, m2, I0, mu_inf)
    bad = np.nonzero(criterion(mu_hi, d_hi / mu_hi) > 0)[0]
    I_end = float(I_hi[bad[0] - 1]) if bad.size else 1e3
    I = np.concatenate([np.geomspace(1e-12, I_end, 600), [I_j * (1 - 1e-9), I_j, I_j * (1 + 1e-9)]])
    d = derivatives(tmp_path, m, I, name=f"d{mu_inf}")
    Cr = criterion(d["mu"], d["dmu_dlnI"] / d["mu"])
    assert np.all(Cr <= 1e-14), (I[Cr > 1e-14], Cr[Cr > 1e-14])
    below, at, above = d["mu"][-3:]
    assert abs(below - at) <= 1e-8 * at and abs(above - at) <= 1e-8 * at
    sb, sa = d["dmu_dlnI"][-3], d["dmu_dlnI"][-1]
    assert abs(sb - sa) <= 1e-7 * sa
    # above the join the law itself
    keep = I[:-3] > I_j
    assert rel(d["mu"][:-3][keep], _jfp(I[:-3][keep], ms, m2, I0, mu_inf)[0]) <= 1e-13
    assert consts["I_neutral"] < I_j
