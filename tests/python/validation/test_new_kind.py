"""A newcomer's validation kind: one module of its own, registered by that module alone.

docs/architecture.md says a new tutorial kind is a module with ``validate(case, spec, outdir)``
that calls :func:`ektfoam.validation.spec.register_kind`; nothing outside it is edited. This test
writes such a module outside the package (as a user's plugin would be), imports it, and validates
a case through the same ``validate_case`` the ``ektfoam validate`` command uses.
"""
from __future__ import annotations

import importlib
import sys
import textwrap
from pathlib import Path

import pytest

from ektfoam.validation import spec as validation_spec
from ektfoam.validation.command import validate_case

TOY = textwrap.dedent(
    '''
    """Toy kind: the case's constant/answer must hold 42."""
    from pathlib import Path

    from ektfoam.validation.report import Check
    from ektfoam.validation.spec import register_kind, tolerances

    DEFAULTS = {"answerTolerance": 1e-12}
    register_kind("toyAnswer", __name__)


    def validate(case: Path, spec: dict, outdir: Path) -> list[Check]:
        tol = tolerances(spec, DEFAULTS)
        value = float((Path(case) / "constant" / "answer").read_text())
        return [Check("answer", value, 42.0, abs(value / 42.0 - 1), tol["answerTolerance"])]
    '''
)

HEADER = "FoamFile\n{\n    version 2.0;\n    format ascii;\n    class dictionary;\n    object ektValidation;\n}\n"


def _case(root: Path, answer: str, extra: str = "") -> Path:
    case = root / f"case{answer}"
    (case / "system").mkdir(parents=True)
    (case / "constant").mkdir()
    (case / "system" / "ektValidation").write_text(HEADER + f"kind toyAnswer;\n{extra}")
    (case / "constant" / "answer").write_text(answer)
    return case


@pytest.fixture
def kinds():
    """The registry, restored afterwards (in place: every module holds the same dict)."""
    saved = dict(validation_spec.KINDS)
    yield validation_spec.KINDS
    validation_spec.KINDS.clear()
    validation_spec.KINDS.update(saved)


@pytest.fixture
def toy_kind(kinds, tmp_path, monkeypatch):
    (tmp_path / "ektfoam_toy_kind.py").write_text(TOY)
    monkeypatch.syspath_prepend(str(tmp_path))
    monkeypatch.delitem(sys.modules, "ektfoam_toy_kind", raising=False)
    importlib.import_module("ektfoam_toy_kind")


def test_toy_kind_validates_through_the_command(toy_kind, tmp_path):
    _, checks = validate_case(_case(tmp_path, "42"))
    assert [c.quantity for c in checks] == ["answer"] and checks[0].passed
    _, checks = validate_case(_case(tmp_path, "41"))
    assert not checks[0].passed
    _, checks = validate_case(_case(tmp_path, "41.99", "answerTolerance 1e-3;\n"))
    assert checks[0].passed  # the spec's tolerance, through the shared tolerances()


def test_unregistered_kind_is_refused(tmp_path):
    with pytest.raises(ValueError, match="kind 'toyAnswer' is not one of"):
        validate_case(_case(tmp_path, "42"))


def test_a_kind_has_one_module(kinds):
    with pytest.raises(ValueError, match="already validated by ektfoam.validation.plane_shear"):
        validation_spec.register_kind("planeShear", "somewhere.else")
    with pytest.raises(ValueError, match="non-empty word"):
        validation_spec.register_kind("", "somewhere")
    validation_spec.register_kind("planeShear", "ektfoam.validation.plane_shear")  # the same: fine
