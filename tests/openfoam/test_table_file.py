"""The C++ law ``tableFile`` reads tables written by Python: same formula (1e-13 relative),
certified error independently re-checked, corrupted or foreign tables refused clearly."""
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
from ektfoam.tables import Table, build_ekt_table, build_user_table, write_table  # noqa: E402


def _case(tmp_path: Path, table: Table | None, e_n=0.7, mu_p=0.5, name="case", entries=None) -> Path:
    extra = entries if entries is not None else f'file "<constant>/ektTable"; e_n {e_n!r}; mu_p {mu_p!r};'
    model = gh.Model(law="tableFile", regularisation="none", reg={}, write_fields=(), extra=extra)
    case = gh.eval_case(tmp_path / name, model)
    if table is not None:
        write_table(table, case / "constant" / "ektTable")
    return case


def _eval(case: Path, I) -> np.ndarray:
    proc = gh.ekteval(case, "-I", gh.fmt_list(I))
    _, cols, rows = gh.parse_ekteval(proc.stdout)
    assert cols[:3] == ["I", "mu", "alpha"]
    return rows


@pytest.fixture(scope="module")
def table8():
    return build_ekt_table(EKT(0.7, 0.5), 1e-8, 1e-8, 2.0)


def test_python_and_cpp_tables_agree_to_1e13(openfoam, tmp_path, table8):
    rng = np.random.default_rng(7)
    I = np.concatenate([[0.0, 1e-14, 1e-9, 1e-8, 2.0, 5.0, 1e3],
                        np.exp(rng.uniform(math.log(1e-8), math.log(2.0), 300))])
    rows = _eval(_case(tmp_path, table8), I)
    np.testing.assert_array_equal(rows[:, 0], I)
    e_mu = gh.rel_err(rows[:, 1], table8.mu(I))
    e_al = gh.rel_err(rows[:, 2], table8.volume_fraction(I))
    print(f"tableFile vs Python Table: mu {e_mu:.2e}, alpha {e_al:.2e}")
    assert e_mu <= 1e-13 and e_al <= 1e-13


def test_certified_error_holds_through_ektEval(openfoam, tmp_path, table8):
    """Done-when of issue 5, through the C++ side: random I in [1e-8, 2] against the theory."""
    m = EKT(0.7, 0.5)
    rng = np.random.default_rng(11)
    I = np.exp(rng.uniform(math.log(1e-8), math.log(2.0), 2000))
    rows = _eval(_case(tmp_path, table8), I)
    assert gh.rel_err(rows[:, 1], m.mu(I)) <= 1e-8
    assert gh.rel_err(rows[:, 2], m.volume_fraction(I)) <= 1e-8


def test_user_table_through_the_same_path(openfoam, tmp_path):
    """A user's curve (no volume fraction) read by the same law: mu as Python, no alpha column."""
    I = np.geomspace(1e-4, 1, 30)
    mu = 0.38 + 0.26 / (1 + 0.279 / I)
    t = build_user_table(I, mu, None, tolerance=1e-6, source="jop.csv")
    case = _case(tmp_path, t, entries='file "<constant>/ektTable";')
    Iq = np.concatenate([I, np.geomspace(1e-5, 3, 57)])
    proc = gh.ekteval(case, "-I", gh.fmt_list(Iq))
    _, cols, rows = gh.parse_ekteval(proc.stdout)
    assert cols == ["I", "mu"]  # a user curve has no alpha: none is made up
    assert gh.rel_err(rows[:, 1], t.mu(Iq)) <= 1e-13
    assert gh.rel_err(rows[:30, 1], mu) <= 1e-6  # through the data points
    # e_n given for a user curve is refused
    bad = _case(tmp_path, t, name="bad", entries='file "<constant>/ektTable"; e_n 0.7; mu_p 0.5;')
    proc = gh.ekteval(bad, "-I", "(0.1)", check=False)
    assert proc.returncode != 0 and "e_n' is not used" in proc.stdout + proc.stderr


def _sub(path: Path, pattern: str, repl: str) -> None:
    text, n = re.subn(pattern, repl, path.read_text(), count=1, flags=re.S)
    assert n == 1, pattern
    path.write_text(text)


# (edit of the table file, words the error must contain)
CORRUPTIONS = {
    "edited parameter": (r"mu_p\s+0\.5;", "mu_p 0.45;", ["mu_p = 0.45", "mu_p = 0.5"]),
    "truncated list": (r"(segment0.*?\n    mu\n\d+\n\(\n)[^\n]+\n", r"\1", ["ektTable"]),
    "nan value": (r"(segment1.*?\n    alpha\n\d+\n\(\n)([^ \n]+)", r"\1nan", ["ektTable"]),
    "non-monotone axis": (r"(segment0\n\{\n    sStart  )([^;]+)", r"\g<1>100.0", ["sStart", "increase"]),
    "wrong revision": (r"formatRevision\s+1;", "formatRevision 7;", ["formatRevision 7", "revision 1"]),
    "edited value": (None, None, ["edited", "alpha"]),
    "missing keyword": (r"nNodes\s+\d+;\n", "", ["nNodes", "missing"]),
}


@pytest.mark.parametrize("name", sorted(CORRUPTIONS))
def test_corrupted_table_is_refused(openfoam, tmp_path, table8, name):
    pattern, repl, words = CORRUPTIONS[name]
    case = _case(tmp_path, table8)
    path = case / "constant" / "ektTable"
    if pattern is None:  # one alpha off by 1e-9: still monotone and well formed, not the theory's
        seg = table8.segments[0]
        alpha = seg.alpha.copy()
        alpha[seg.n // 2] *= 1 + 1e-9
        edited = Table([type(seg)(seg.s0, seg.s1, seg.mu, seg.dmu, alpha, seg.dalpha),
                        *table8.segments[1:]], table8.mu_s, table8.alpha_s, table8.header)
        write_table(edited, path)
    else:
        _sub(path, pattern, repl)
    proc = gh.ekteval(case, "-I", "(0.01)", check=False)
    out = proc.stdout + proc.stderr
    assert proc.returncode != 0, out[-2000:]
    for w in words:
        assert w in out, (w, out[-2000:])


def test_missing_table_file(openfoam, tmp_path):
    case = _case(tmp_path, None)
    proc = gh.ekteval(case, "-I", "(0.01)", check=False)
    out = proc.stdout + proc.stderr
    assert proc.returncode != 0 and "no such table file" in out and "ektfoam table" in out


def test_case_parameters_must_match(openfoam, tmp_path, table8):
    case = _case(tmp_path, table8, e_n=0.8)
    proc = gh.ekteval(case, "-I", "(0.01)", check=False)
    out = proc.stdout + proc.stderr
    assert proc.returncode != 0 and "e_n = 0.7" in out and "e_n = 0.8" in out
