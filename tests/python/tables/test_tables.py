"""Lookup tables: interpolation formula, certified error, file format, corruption, CLI.

Independent facts used: cubic Hermite reproduces any cubic exactly; the certified error
must hold at points the generator never saw; a table file must read back bit for bit.
"""
from __future__ import annotations

import math
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from ektfoam.model import EKT
from ektfoam.tables import Segment, Table, TableError, build_ekt_table, build_user_table, read_table, write_table
from ektfoam.tables.table import hermite


@pytest.fixture(scope="module")
def model():
    return EKT(e_n=0.7, mu_p=0.5)


@pytest.fixture(scope="module")
def table8(model):
    return build_ekt_table(model, 1e-8, 1e-8, 2.0)


def test_hermite_reproduces_cubics_exactly():
    rng = np.random.default_rng(1)
    c = rng.normal(size=4)
    p = np.polynomial.Polynomial(c)
    dp = p.deriv()
    s0, s1, n = -3.0, 2.0, 7
    s = s0 + np.arange(n + 1) * ((s1 - s0) / n)
    seg = Segment(s0, s1, p(s), dp(s), p(s), dp(s))
    x = rng.uniform(s0, s1, 1000)
    assert np.allclose(hermite(x, seg, seg.mu, seg.dmu), p(x), rtol=0, atol=1e-13)


def test_certified_error_holds_at_random_points(model, table8):
    """Done-when of issue 5: tolerance 1e-8, e_n 0.7, mu_p 0.5, I in [1e-8, 2]."""
    err = table8.header["certifiedError"]
    assert err["mu"] <= 1e-8 and err["alpha"] <= 1e-8
    rng = np.random.default_rng(2026)
    I = np.exp(rng.uniform(math.log(1e-8), math.log(2.0), 50_000))
    e_mu = np.max(np.abs(table8.mu(I) / model.mu(I) - 1))
    e_al = np.max(np.abs(table8.volume_fraction(I) / model.volume_fraction(I) - 1))
    assert e_mu <= 1e-8 and e_al <= 1e-8
    # the certificate is not loose by orders of magnitude either (it is a measured max)
    assert e_mu <= err["mu"] * 1.05 + 1e-16


def test_fewest_nodes(model, table8):
    """One interval fewer in any segment misses the acceptance level (the tolerance less the headroom)."""
    from ektfoam.tables.build import CERTIFICATE_HEADROOM, Exact, _segment, segment_errors

    exact = Exact(model.mu, model.dmu_dlnI, model.volume_fraction, model.dalpha_dlnI)
    for seg in table8.segments:
        if seg.n == 1:
            continue
        fewer = _segment(exact, seg.s0, seg.s1, seg.n - 1)
        e_mu, e_al, _ = segment_errors(fewer, exact)
        assert max(e_mu, e_al) > CERTIFICATE_HEADROOM * 1e-8


def test_segments_split_at_theory_kinks(model):
    t = build_ekt_table(model, 1e-6, 1e-8, 10.0)
    cuts = [math.exp(s.s1) for s in t.segments[:-1]]
    assert cuts == pytest.approx(sorted([model.I_freeze, model.I_dense]), rel=1e-14)
    # above I(0.49) mu is the constant mu_inf: exactly
    I = np.geomspace(model.I_freeze * 1.001, 10, 50)
    assert np.all(t.mu(I) == pytest.approx(model.mu_inf, rel=1e-15))


def test_limits_below_and_above_range(model, table8):
    assert table8.mu(0.0) == model.mu_s
    assert table8.volume_fraction(0.0) == model.nu_s
    # I^2 asymptote: continuous at I_min, and the theory's own I^2 law below it
    I = np.array([1e-12, 1e-10, 1e-9])
    assert np.allclose(table8.mu(I), model.mu(I), rtol=1e-12, atol=0)
    assert table8.mu(1e-8 * (1 - 1e-12)) == pytest.approx(table8.mu(1e-8), rel=1e-12)
    assert table8.mu(1e6) == table8.mu(2.0)
    assert np.all(np.isfinite(table8.mu([0, 1e-300, 1e300, np.inf])))
    with pytest.raises(ValueError, match=r"I = -1.0 is outside the legal range \[0, inf\]"):
        table8.mu([-1.0])
    with pytest.raises(ValueError, match="I = nan at index .* is not a number; legal"):
        table8.mu([np.nan])


def test_file_round_trip_is_exact(tmp_path, table8):
    path = tmp_path / "ektTable"
    write_table(table8, path)
    back = read_table(path, expect={"e_n": 0.7, "mu_p": 0.5})
    for a, b in zip(table8.segments, back.segments):
        assert a.s0 == b.s0 and a.s1 == b.s1
        for k in ("mu", "dmu", "alpha", "dalpha"):
            assert np.array_equal(getattr(a, k), getattr(b, k))
    I = np.geomspace(1e-9, 3, 777)
    assert np.array_equal(table8.mu(I), back.mu(I))
    assert back.header["certifiedError"]["mu"] == table8.header["certifiedError"]["mu"]


def _corrupt(path: Path, pattern: str, repl: str, count: int = 1) -> None:
    text = path.read_text()
    new, n = re.subn(pattern, repl, text, count=count, flags=re.S)
    assert n, f"pattern {pattern!r} not found"
    path.write_text(new)


CORRUPTIONS = {
    "wrong revision": (r"formatRevision\s+1;", "formatRevision  2;", "formatRevision"),
    "edited parameter": (r"mu_p\s+0\.5;", "mu_p            0.4;", "mu_p"),
    "truncated list": (r"(segment0.*?mu\n)(\d+)(\n\(\n)([^\n]+\n)", r"\1\2\3", "segment0|mu|length|nNodes|size"),
    "nan value": (r"(segment1.*?alpha\n\d+\n\(\n)([^ \n]+)", r"\1nan", "alpha|finite|number|nan"),
    "non-monotone axis": (r"(segment0\n\{\n    sStart  )([^;]+)", r"\g<1>100.0", "sStart|increasing|axis"),
    "missing keyword": (r"nSegments\s+\d+;\n", "", "nSegments"),
}


@pytest.mark.parametrize("name", sorted(CORRUPTIONS))
def test_corrupted_tables_fail_clearly(tmp_path, table8, name):
    pattern, repl, message = CORRUPTIONS[name]
    path = tmp_path / "ektTable"
    write_table(table8, path)
    _corrupt(path, pattern, repl)
    with pytest.raises(TableError, match=message):
        read_table(path, expect={"e_n": 0.7, "mu_p": 0.5})


def test_missing_table_file(tmp_path):
    with pytest.raises(FileNotFoundError, match="ektTable"):
        read_table(tmp_path / "ektTable")


def test_user_table_reproduces_its_data_and_checks_it():
    # a smooth synthetic curve: the JFP law with Jop et al.'s glass-bead values
    I = np.geomspace(1e-4, 1, 40)
    mu = 0.38 + (0.64 - 0.38) / (1 + 0.279 / I)
    phi = 0.6 - 0.1 * I
    t = build_user_table(I, mu, phi, tolerance=1e-5, source="synthetic")
    assert np.allclose(t.mu(I), mu, rtol=1e-5, atol=0)
    assert np.allclose(t.volume_fraction(I), phi, rtol=1e-5, atol=0)
    assert t.header["certifiedError"]["mu"] <= 1e-5
    with pytest.raises(TableError, match="non-decreasing"):
        build_user_table(I, mu[::-1], phi)
    bad = mu.copy()
    bad[3] = np.nan
    with pytest.raises(TableError, match="row 4"):
        build_user_table(I, bad, phi)
    with pytest.raises(TableError, match="increase strictly"):
        build_user_table(I[::-1], mu, phi)


def _cli(*args, cwd=None):
    return subprocess.run([sys.executable, "-m", "ektfoam.cli", "table", *args],
                          capture_output=True, text=True, cwd=cwd)


def test_cli_writes_a_certified_table(tmp_path):
    out = tmp_path / "constant" / "ektTable"
    r = _cli("--e-n", "0.7", "--mu-p", "0.5", "--tolerance", "1e-6", "--output", str(out))
    assert r.returncode == 0, r.stderr
    assert "certified" in r.stdout
    t = read_table(out, expect={"e_n": 0.7, "mu_p": 0.5})
    assert t.header["certifiedError"]["mu"] <= 1e-6


@pytest.mark.parametrize("args, message", [
    (("--e-n", "1.5", "--mu-p", "0.5"), "e_n"),
    (("--e-n", "0.7", "--mu-p", "-1"), "mu_p"),
    (("--e-n", "0.7", "--mu-p", "0.5", "--tolerance", "0.5"), "tolerance"),
    (("--e-n", "0.7", "--mu-p", "0.5", "--I-min", "0"), "I_min"),
    (("--e-n", "0.7", "--mu-p", "0.5", "--I-min", "1", "--I-max", "0.1"), "I_max"),
    (("--e-n", "0.7"), "--mu-p"),
])
def test_cli_bad_arguments_fail_without_output(tmp_path, args, message):
    out = tmp_path / "ektTable"
    r = _cli(*args, "--output", str(out))
    assert r.returncode == 2
    assert message in r.stderr
    assert list(tmp_path.iterdir()) == []
