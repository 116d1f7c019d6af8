"""The fuzz suite, bounded for CI: a fixed-seed sample of each input kind through the
command, every outcome held to docs/reliability.md's promises (tests/fuzzkit.py). The
campaign (``python3 bench/fuzz.py``) runs the same cases by the hundred thousand."""

from __future__ import annotations

import random

import pytest

from . import fuzzkit as F
from .conftest import sized, val_binary

# cases per kind in the thorough profile; the quick default runs a quarter (conftest.sized)
PER_KIND = {"pddl": 1600, "sas": 1200, "plan": 1200, "scene": 600, "cli": 1200,
            "surface": 800}


@pytest.fixture(scope="module")
def seeds() -> F.Seeds:
    return F.Seeds.load()


@pytest.mark.parametrize("kind", F.KINDS)
def test_fuzz_sample(tmp_path, seeds, kind):
    rng = random.Random(f"ci-{kind}")
    val = val_binary()
    broken, reached = [], set()
    for i in range(sized(PER_KIND[kind])):
        case = F.make_case(kind, rng, seeds)
        folder = tmp_path / str(i)
        folder.mkdir()
        o = F.run_case(case, folder, val)
        reached.add(o.code)
        if o.problem:
            broken.append(f"{o.problem}: {case.note} {case.argv} -> {o.code}: "
                          f"{o.err.strip()[-300:]}")
    assert not broken, "\n".join(broken[:10])
    # the sample must reach past the parser: some mutants are still solved or validated
    assert 0 in reached or kind in ("cli", "surface"), reached
