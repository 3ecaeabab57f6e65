"""The keyword reference of granularMuICoeffs is stated once, in C++, and every copy matches it.

`ektEval -keywords` prints the reference (src/ektRheology/granularRheology/granularMuIKeywords.C)
as a markdown table, then the keywords each registered part of the model accepts
(``# law EKTtable: e_n mu_p ...``). These tests fail when

- the table of docs/configuration.md or the \\table of granularMuI.H differs from it (paste the
  output of ``ektEval -keywords`` there);
- the reference lists a keyword that no part of the reader accepts, or the reader accepts one
  the reference does not list (a new law, regularisation or core keyword without its row);
- an example dictionary (README.md, docs/configuration.md, granularMuI.H) uses an unknown
  keyword or lists the laws / regularisations / low-I types other than the registered ones.
"""
from __future__ import annotations

import re
import subprocess
from pathlib import Path

import pytest

HEADER = Path("src/ektRheology/viscosityModels/granularMuI/granularMuI.H")
DOCS = Path("docs/configuration.md")
README = Path("README.md")


@pytest.fixture(scope="module")
def reference(openfoam, tmp_path_factory):
    """(table lines, {scope: keywords}) as ektEval prints them."""
    cwd = tmp_path_factory.mktemp("keywords")
    proc = subprocess.run(["ektEval", "-keywords"], cwd=cwd, capture_output=True, text=True,
                          timeout=60, check=False)
    assert proc.returncode == 0, proc.stderr[-2000:]
    table = [line for line in proc.stdout.splitlines() if line.startswith("|")]
    scopes: dict[str, list[str]] = {}
    for line in proc.stdout.splitlines():
        m = re.match(r"^# (.+?): ?(.*)$", line)
        if m:
            scopes[m.group(1)] = m.group(2).split()
    assert len(table) > 2 and scopes, proc.stdout
    return table, scopes


def _cells(line: str) -> list[str]:
    return [c.strip() for c in line.strip().strip("|").split(" | ")]


def _names(table: list[str]) -> list[str]:
    return [_cells(line)[0].strip("`") for line in table[2:]]


def _registered(scopes: dict[str, list[str]], kind: str) -> set[str]:
    return {s.split()[1] for s in scopes if s.startswith(kind + " ")}


def test_docs_table_is_the_reference(reference, repo_root):
    table, _ = reference
    lines = (repo_root / DOCS).read_text().splitlines()
    start = lines.index(table[0])
    docs = []
    for line in lines[start:]:
        if not line.startswith("|"):
            break
        docs.append(line)
    assert docs == table, "docs/configuration.md differs from `ektEval -keywords`:\n" + "\n".join(
        f"- {a}\n+ {b}" for a, b in zip(docs, table) if a != b) + (
        f"\n(rows: docs {len(docs)}, reference {len(table)})")


def test_header_table_is_the_reference(reference, repo_root):
    table, _ = reference
    text = (repo_root / HEADER).read_text()
    m = re.search(r"Keywords of granularMuICoeffs.*?\\table\n(.*?)\\endtable", text, re.S)
    assert m, "granularMuI.H has no keyword \\table"
    rows = [_cells(line) for line in m.group(1).splitlines()[1:] if line.strip()]
    expected = [[c.replace("`", "") for c in _cells(line)] for line in table[2:]]
    assert rows == expected, "granularMuI.H's keyword table differs from `ektEval -keywords`"


def test_reference_lists_exactly_the_accepted_keywords(reference):
    table, scopes = reference
    names = _names(table)
    assert len(names) == len(set(names)), "a keyword has two rows"
    accepted = set()
    for keys in scopes.values():
        accepted.update(keys)
    assert set(names) == accepted, (
        f"in the reference only: {sorted(set(names) - accepted)}; "
        f"accepted but not in the reference: {sorted(accepted - set(names))}")


def test_choice_cells_are_the_registered_names(reference):
    table, scopes = reference
    rows = {_cells(line)[0].strip("`"): _cells(line) for line in table[2:]}
    for key, kind in (("law", "law"), ("regularisation", "regularisation")):
        listed = set(re.findall(r"`(\w+)`", rows[key][2]))
        assert listed == _registered(scopes, kind), key
    listed = set(re.findall(r"`(\w+)`", rows["lowIRegularisation"][2]))
    assert listed == _registered(scopes, "lowIRegularisation")


def _example_blocks(text: str) -> list[str]:
    """The bodies of the granularMuICoeffs { ... } examples in a text."""
    return [m.group(1) for m in re.finditer(r"granularMuICoeffs\s*\{([^{}]*)\}", text)]


@pytest.mark.parametrize("path", [README, DOCS, HEADER], ids=str)
def test_examples_use_reference_keywords_and_registered_names(reference, repo_root, path):
    table, scopes = reference
    names = set(_names(table))
    choices = {kind: _registered(scopes, kind) for kind in ("law", "regularisation", "lowIRegularisation")}
    blocks = _example_blocks((repo_root / path).read_text())
    assert blocks, f"no granularMuICoeffs example in {path}"
    for block in blocks:
        for line in block.splitlines():
            code, _, comment = line.partition("//")
            for statement in code.split(";"):
                words = statement.split()
                if words:
                    assert words[0] in names, f"{path}: unknown keyword '{words[0]}' in an example"
            # "A | B | C" alternatives in a comment: exactly the registered names of one kind
            for alt in re.findall(r"\w+(?:\s*\|\s*\w+)+", comment):
                listed = set(re.split(r"\s*\|\s*", alt))
                kinds = [k for k, v in choices.items() if (listed - {"none"}) & v]
                for kind in kinds:
                    assert listed == choices[kind], (
                        f"{path}: '{alt.strip()}' lists the {kind} choices, registered are "
                        f"{sorted(choices[kind])}")
