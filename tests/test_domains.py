"""The compact U-TAMP domain against the paper's literal reading (the test oracle).

On the five reference problems, every plan of the compact encoding must be a valid plan of
the literal domain (checked by VAL and the lifted validator), unsolvability must agree, and
the compact encoding must ground to no more operators.
"""

from __future__ import annotations

import re

import pytest

from utamp.domains import domain_text
from utamp.execution.problem import static_facts
from utamp.geometry import legal_placements
from utamp.search import solve
from utamp.search.ground import ground
from utamp.search.pddl import load

from .conftest import REFERENCE, REFERENCE_PROBLEMS, assert_plan_valid

LITERAL = REFERENCE / "reference-domain.pddl"


def compact_problem(name: str) -> str:
    """The reference problem plus the compact domain's extra static facts."""
    text = (REFERENCE / f"{name}.pddl").read_text()
    grasps = [tuple(m) for m in re.findall(r"\(isgrasp (\S+) (\S+) (\S+)\)", text)]
    extra = [f for f in static_facts(grasps, legal_placements())
             if f.startswith(("(allowed-placement", "(grasp-free"))]
    # sizes are not in the literal reading: every thing may hold every other
    objects = re.search(r"\(:objects(.*?)- thing", text, re.S).group(1).split()
    extra += [f"(can-support {a} {b})" for a in objects for b in objects if a != b]
    return text.replace("(:init", "(:init\n    " + "\n    ".join(extra), 1)


@pytest.mark.parametrize("name", REFERENCE_PROBLEMS)
def test_compact_plans_are_literal_plans(tmp_path, name):
    prob = compact_problem(name)
    compact = solve(domain_text("hybrid"), prob)
    literal = solve(LITERAL, REFERENCE / f"{name}.pddl")
    assert compact.status == literal.status
    if compact.solved:
        assert_plan_valid(tmp_path, LITERAL, REFERENCE / f"{name}.pddl", compact.plan)
        assert len(compact.plan) == len(literal.plan)


@pytest.mark.parametrize("name", REFERENCE_PROBLEMS)
def test_compact_grounds_smaller(name):
    c = ground(*load(domain_text("hybrid"), compact_problem(name)))
    lit = ground(*load(LITERAL, REFERENCE / f"{name}.pddl"))
    assert c.stats["reachable_actions"] <= lit.stats["reachable_actions"]
    assert c.n_ops <= lit.n_ops


def test_modes_keep_their_actions():
    from utamp.search.pddl import parse_domain
    names = {m: [a.name for a in parse_domain(domain_text(m)).actions]
             for m in ("support", "container", "hybrid")}
    assert names["support"] == ["pick", "place"]
    assert names["container"] == ["pick-space", "place-space"]
    assert len(names["hybrid"]) == 6
    with pytest.raises(ValueError, match="unknown mode"):
        domain_text("juggling")


def test_static_facts_counts():
    facts = static_facts()
    assert sum(f.startswith("(base2base") for f in facts) == 222
    assert sum(f.startswith("(isgrasp") for f in facts) == 24
    assert sum(f.startswith("(grasp-free") for f in facts) == 24
    assert sum(f.startswith("(allowed-placement") for f in facts) == 37
