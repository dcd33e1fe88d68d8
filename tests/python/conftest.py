# SPDX-License-Identifier: GPL-3.0-or-later
"""Shared paths: the repository's own drawings (tests/data, examples)."""

import json
import pathlib

import pytest

DATA = pathlib.Path(__file__).resolve().parents[1] / "data"


def corpus():
    """(path, expected) for every drawing of tests/data/sketches/index.json (its generated/
    entries are in tests/data/generated) and of tests/data/real/README.md's table; expected
    holds genus and, where the index gives it, components."""
    index = json.loads((DATA / "sketches" / "index.json").read_text())
    cases = []
    for e in index["sketches"]:
        path = DATA / "sketches" / e["sketch"]
        cases.append((path if path.exists() else DATA / e["sketch"], e))
    for row in (DATA / "real" / "README.md").read_text().splitlines():
        cells = [c.strip() for c in row.strip("|").split("|")]
        if len(cells) == 4 and cells[0].endswith(".json"):
            cases.append((DATA / "real" / cells[0],
                          {"genus": int(cells[2]), "components": int(cells[3])}))
    return [pytest.param(path, e, id=path.parent.name + "/" + path.name) for path, e in cases]


@pytest.fixture
def bean():
    return DATA / "sketches" / "bean.json"
