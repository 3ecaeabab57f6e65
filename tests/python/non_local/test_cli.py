"""ektfoam nonlocal-incline / hstop: outputs, and bad input ends in one line with no partial output."""
from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest

from ektfoam.cli import main


def test_nonlocal_incline_writes_profile(tmp_path, capsys, check_identities) -> None:
    out = tmp_path / "run"
    rc = main(["nonlocal-incline", "--e-n", "0.7", "--mu-p", "0.5", "--theta", "26", "--h", "0.01",
               "--base", "jj:specularity=0.8,restitution=0.6", "--output", str(out)])
    assert rc == 0
    data = json.loads((out / "profile.json").read_text())
    for k in ("y", "u", "T", "nu", "p", "s"):
        assert len(data[k]) == len(data["y"]) > 100
    assert data["params"]["base"].startswith("jj:specularity=0.8,restitution=0.6")
    assert data["params"]["theta_deg"] == 26 and data["params"]["h"] == 0.01
    assert (out / "profile.png").stat().st_size > 10_000
    assert np.all(np.diff(data["y"]) > 0) and data["y"][0] == 0.0
    assert "surface velocity" in capsys.readouterr().out
    # the file itself satisfies the balances (momentum, constitutive, energy) to 1e-6
    from ektfoam.non_local.layers import Profile

    check_identities(Profile.from_json(out / "profile.json"))


def test_constant_density_option(tmp_path) -> None:
    out = tmp_path / "c"
    assert main(["nonlocal-incline", "--e-n", "0.7", "--mu-p", "0.5", "--theta", "26", "--h", "0.01",
                 "--density", "constant", "--rho", "1400", "--output", str(out)]) == 0
    data = json.loads((out / "profile.json").read_text())
    assert data["params"]["density"] == "constant" and data["params"]["rho"] == 1400


def test_hstop_prints_one_line_per_angle(capsys) -> None:
    assert main(["hstop", "--e-n", "0.7", "--mu-p", "0.5", "--theta", "20", "24", "32", "--no-check"]) == 0
    lines = [ln for ln in capsys.readouterr().out.splitlines() if not ln.startswith("#")]
    assert [float(ln.split()[0]) for ln in lines] == [20.0, 24.0, 32.0]
    assert "stops" in lines[0] and "finite" in lines[1] and "accelerates" in lines[2]
    assert 0 < float(lines[1].split()[1]) < 100


BAD = [
    (["nonlocal-incline", "--e-n", "0.7", "--mu-p", "0.5", "--theta", "26", "--h", "0"], "h = 0"),
    (["nonlocal-incline", "--e-n", "0.7", "--mu-p", "0.5", "--theta", "26", "--h", "-0.1"], "h = -0.1"),
    (["nonlocal-incline", "--e-n", "0.7", "--mu-p", "0.5", "--theta", "90", "--h", "0.01"], "theta = 90"),
    (["nonlocal-incline", "--e-n", "0.7", "--mu-p", "0.5", "--theta", "0", "--h", "0.01"], "theta = 0"),
    (["nonlocal-incline", "--e-n", "0.7", "--mu-p", "0.5", "--theta", "15", "--h", "0.01"], "stops at any depth"),
    (["nonlocal-incline", "--e-n", "0.7", "--mu-p", "0.5", "--theta", "26", "--h", "0.01",
      "--base", "jj:specularity=1.5,restitution=0.7"], "specularity = 1.5"),
    (["nonlocal-incline", "--e-n", "0.7", "--mu-p", "0.5", "--theta", "26", "--h", "0.01",
      "--base", "jj:specularity=1,restitution=-0.1"], "restitution = -0.1"),
    (["nonlocal-incline", "--e-n", "0.7", "--mu-p", "0.5", "--theta", "26", "--h", "0.01",
      "--base", "rough"], "not a wall model"),
    (["nonlocal-incline", "--e-n", "0.7", "--mu-p", "0.5", "--theta", "26", "--h", "0.0002"], "no converged steady"),
    (["nonlocal-incline", "--e-n", "1.5", "--mu-p", "0.5", "--theta", "26", "--h", "0.01"], "e_n = 1.5"),
    (["hstop", "--e-n", "0.7", "--mu-p", "0.5", "--theta", "95"], "--theta = 95"),
    (["hstop", "--e-n", "0.7", "--mu-p", "0.5", "--theta", "25", "--base", "jj:specularity=0"], "specularity"),
]


@pytest.mark.parametrize("argv,fragment", BAD)
def test_bad_input_one_line_no_output(tmp_path, capsys, argv, fragment) -> None:
    out = tmp_path / "out"
    args = argv + (["--output", str(out)] if argv[0] == "nonlocal-incline" else [])
    assert main(args) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and fragment in err[0], err
    assert not out.exists()
    assert list(tmp_path.iterdir()) == []  # no temporary folder left behind


def test_output_taken_is_refused(tmp_path, capsys) -> None:
    (tmp_path / "taken").mkdir()
    (tmp_path / "taken" / "x").write_text("keep")
    assert main(["nonlocal-incline", "--e-n", "0.7", "--mu-p", "0.5", "--theta", "26", "--h", "0.01",
                 "--output", str(tmp_path / "taken")]) == 2
    assert "not empty" in capsys.readouterr().err
    assert (tmp_path / "taken" / "x").read_text() == "keep"


def test_no_traceback_from_the_entry_point(tmp_path) -> None:
    r = subprocess.run([sys.executable, "-m", "ektfoam.cli", "hstop", "--e-n", "0.7", "--mu-p", "0.5",
                        "--theta", "25", "--base", "jj:phi=2,e_w=0.5"], capture_output=True, text=True)
    assert r.returncode == 2 and "Traceback" not in r.stderr and "specularity = 2.0" in r.stderr
