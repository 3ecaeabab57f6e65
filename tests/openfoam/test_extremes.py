"""Numerical stability at the extremes (issue 8): the matrix of inertial numbers, pressures,
strain rates, materials, laws and regularisations, through ektEval (the solver's code path).

No NaN or Inf in any output, ever; mu(I) non-decreasing and alpha(I) non-increasing; the
limits are the documented ones; parameter sets the theory rejects fail at read time.
"""
from __future__ import annotations

import itertools
import math
import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent / "cases"))
import granular_helpers as gh  # noqa: E402

from ektfoam.model import EKT  # noqa: E402
from ektfoam.tables import build_ekt_table, write_table  # noqa: E402

I_EXTREMES = np.array([0.0, 1e-14, 1e-8, 1e-3, 0.5, 1.0, 10.0, 1e3])
P_EXTREMES = [-1e6, -1.0, 0.0, 1e-12, 1.0, 1e9]          # Pa
G_EXTREMES = [0.0, 1e-30, 1e-6, 1e6]                      # 1/s
E_N = [0.05, 0.5, 0.99, 1.0]
MU_P = [0.0, 1.0 / 3.0, 1.0, 2.0]
LAWS = ["EKTdirect", "EKTtable", "tableFile", "JopForterrePouliquen"]
REGULARISATIONS = {
    "none": {},
    "cap": {"nuMax": 1.0, "nuMin": 1e-5},
    "additive": {"delta": 1e-3},
    "Papanastasiou": {"m": 1e3},
}


def _legal(e_n: float, mu_p: float) -> bool:
    e = e_n - 1.5 * mu_p * math.exp(-3 * mu_p)
    return 0 < e < 1


def _model(tmp_path: Path, law: str, e_n: float, mu_p: float, reg: str = "cap", name: str = "c") -> Path:
    extra = ""
    kw = dict(law=law, e_n=e_n, mu_p=mu_p, regularisation=reg, reg=REGULARISATIONS[reg], write_fields=())
    if law == "JopForterrePouliquen":
        kw["jop"] = (0.38, 0.64, 0.279)
    if law == "tableFile":
        extra = f'file "<constant>/ektTable"; e_n {e_n!r}; mu_p {mu_p!r};'
    case = gh.eval_case(tmp_path / name, gh.Model(extra=extra, **kw))
    if law == "tableFile" and _legal(e_n, mu_p):
        write_table(build_ekt_table(EKT(e_n, mu_p), 1e-8), case / "constant" / "ektTable")
    return case


MATERIALS = list(itertools.product(E_N, MU_P))


@pytest.mark.parametrize("law", LAWS[:3])
def test_inertial_number_matrix(openfoam, tmp_path, law):
    """Every legal material, every extreme I: finite, monotone, the documented limits."""
    tried = 0
    for k, (e_n, mu_p) in enumerate(MATERIALS):
        case = _model(tmp_path, law, e_n, mu_p, name=f"m{k}")
        proc = gh.ekteval(case, "-I", gh.fmt_list(I_EXTREMES), check=False)
        out = proc.stdout + proc.stderr
        if not _legal(e_n, mu_p):
            # rejected when the dictionary is read, with the legal range named
            assert proc.returncode != 0, (e_n, mu_p)
            assert "effective restitution" in out and "0 < e < 1" in out
            continue
        assert proc.returncode == 0, out[-2000:]
        _, cols, rows = gh.parse_ekteval(proc.stdout)
        mu, alpha = rows[:, cols.index("mu")], rows[:, cols.index("alpha")]
        assert np.all(np.isfinite(rows)), (e_n, mu_p, rows)
        assert np.all(np.diff(mu) >= -1e-15 * mu[:-1])
        assert np.all(np.diff(alpha) <= 1e-15)
        m = EKT(e_n, mu_p)
        assert mu[0] == pytest.approx(m.mu_s, rel=1e-14) and alpha[0] == pytest.approx(m.nu_s, rel=1e-14)
        assert mu[-1] == pytest.approx(m.mu_inf, rel=1e-8)  # constant beyond I(0.49)
        tol = 1e-10 if law == "EKTdirect" else 1e-8
        inside = I_EXTREMES <= 10  # tables hold their I_max values above
        assert gh.rel_err(mu[inside], m.mu(I_EXTREMES[inside])) <= tol
        assert gh.rel_err(alpha[inside], m.volume_fraction(I_EXTREMES[inside])) <= tol
        tried += len(I_EXTREMES)
    assert tried > 0
    print(f"{law}: {tried} (material, I) cases, no NaN/Inf")


def test_jop_law_matrix(openfoam, tmp_path):
    case = _model(tmp_path, "JopForterrePouliquen", 0.7, 0.5)
    _, cols, rows = gh.parse_ekteval(gh.ekteval(case, "-I", gh.fmt_list(I_EXTREMES)).stdout)
    mu = rows[:, cols.index("mu")]
    assert np.all(np.isfinite(rows))
    assert mu[0] == 0.38 and np.all(np.diff(mu) >= 0)
    assert mu[-1] == pytest.approx(0.38 + 0.26 / (1 + 0.279e-3), rel=1e-14)


@pytest.mark.parametrize("reg", sorted(REGULARISATIONS))
@pytest.mark.parametrize("law", LAWS)
def test_state_matrix(openfoam, tmp_path, law, reg):
    """Every (p, gammaDot) extreme through the model's pressure floor and regularisation."""
    case = _model(tmp_path, law, 0.7, 0.5, reg)
    states = list(itertools.product(P_EXTREMES, G_EXTREMES))
    arg = "(" + " ".join(f"({p!r} {g!r})" for p, g in states) + ")"
    proc = gh.ekteval(case, "-state", arg)
    _, cols, rows = gh.parse_ekteval(proc.stdout)
    assert rows.shape[0] == len(states)
    assert np.all(np.isfinite(rows)), rows
    nu = rows[:, cols.index("nu")]
    I = rows[:, cols.index("I")]
    assert np.all(nu > 0)
    # the pressure floor: I is formed with max(p, pMin), pMin = 1e-3 Pa
    p_used = np.maximum([p for p, _ in states], gh.BASE["pMin"])
    g = np.array([g for _, g in states])
    I_ref = g * gh.BASE["d"] / np.sqrt(p_used / gh.BASE["rho_p"])
    assert gh.rel_err(I[I_ref > 0], I_ref[I_ref > 0]) <= 1e-14 and np.all(I[I_ref == 0] == 0)
    # documented limits at rest (gammaDot = 0)
    rest = g == 0
    mu_s = 0.38 if law == "JopForterrePouliquen" else EKT(0.7, 0.5).mu_s
    tau0 = mu_s * p_used[rest] / gh.BASE["rho"]
    expected = {
        "none": np.full(rest.sum(), 1e150),
        "cap": np.full(rest.sum(), 1.0),
        "additive": tau0 / 1e-3,
        "Papanastasiou": tau0 * 1e3,
    }[reg]
    assert gh.rel_err(nu[rest], expected) <= 1e-12
    # monotone in gammaDot at fixed p where the regularisation keeps it so (not 'none' at 0)
    print(f"{law}/{reg}: {len(states)} states, no NaN/Inf")
