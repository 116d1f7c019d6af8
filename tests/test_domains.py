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


# ------------------------------------------------------------------ the arm test, both

def literal_domain_with_arm() -> str:
    """The literal reading with the arm test in place of each action's Kin line, made
    as ``domain_text(kin="arm")`` makes the compact one (vocabulary.ARM_TESTS)."""
    from utamp.domains import vocabulary as V
    text = LITERAL.read_text()
    parts = re.split(r"(?=\(:action )", text)
    for k, part in enumerate(parts):
        m = re.match(r"\(:action (\S+)", part)
        if m and m.group(1) in V.ARM_TESTS:
            parts[k], n = re.subn(r"\(not \(isopposite \?o[12]-base \?o1-h-p\)\)",
                                  V.ARM_TESTS[m.group(1)], part)
            assert n == 1, (m.group(1), n)
    return "".join(parts).replace("(:predicates", "(:predicates\n    " +
                                  "\n    ".join(V.ARM_DECLARATIONS), 1)


def arm_fact_of(step: str) -> str | None:
    """The arm fact a compact pick, place, pick-space or place-space step needs."""
    w = step.strip("()").split()
    if w[0] in ("pick", "place"):
        return f"(arm-{w[0]} {' '.join(w[1:5])} {w[5]} {w[6]})"
    if w[0] in ("pick-space", "place-space"):
        return f"(arm-{w[0].split('-')[0]} {w[1]} {w[2]} in in {w[3]} {w[4]})"
    return None


def random_arm_facts(name: str, seed: int) -> list[str]:
    """What an arm might allow: every pick and place of every thing on every other
    (upright) or into it (a space), with each grasp of the problem, each kept with
    probability 1/2, but those the plan under the paper's Kin takes, kept; ``seed`` 2
    drops the first of these too, so that the plan must change or none is left."""
    import random
    rng = random.Random(seed)
    problem = (REFERENCE / f"{name}.pddl").read_text()
    things = re.search(r"\(:objects(.*?)- thing", problem, re.S).group(1).lower().split()
    grasps = sorted(set(re.findall(r"\(isgrasp (\S+) (\S+) \S+\)", problem)))
    paper = solve(domain_text("hybrid"), compact_problem(name))
    used = [f for f in map(arm_fact_of, paper.plan) if f]
    out = list(dict.fromkeys(used))
    for o in things:
        for s in things:
            for where in (("under", "on"), ("in", "in")):
                for palm, f1 in grasps:
                    for fact in ("arm-pick", "arm-place"):
                        f = f"({fact} {o} {s} {where[0]} {where[1]} {palm} {f1})"
                        if o != s and f not in used and rng.random() < 0.5:
                            out.append(f)
    if seed == 2 and used:
        out.remove(used[0])
    return out


@pytest.mark.parametrize("name", REFERENCE_PROBLEMS)
@pytest.mark.parametrize("seed", [1, 2])
def test_under_the_arm_test_compact_plans_are_literal_plans(tmp_path, name, seed):
    """The arm's facts mean the same in both domains: the same verdict, and the compact
    plan valid in the literal domain with the same facts."""
    arm = random_arm_facts(name, seed)

    def with_arm(text: str) -> str:
        return text.replace("(:init", "(:init\n    " + "\n    ".join(arm), 1)
    literal_domain, literal_problem = literal_domain_with_arm(), with_arm(
        (REFERENCE / f"{name}.pddl").read_text())
    compact = solve(domain_text("hybrid", kin="arm"), with_arm(compact_problem(name)))
    literal = solve(literal_domain, literal_problem)
    assert compact.status == literal.status
    if compact.solved:
        (tmp_path / "d.pddl").write_text(literal_domain)
        (tmp_path / "p.pddl").write_text(literal_problem)
        assert_plan_valid(tmp_path, tmp_path / "d.pddl", tmp_path / "p.pddl", compact.plan)
        for step in compact.plan:          # every pick and place one the arm allows
            assert arm_fact_of(step) in arm + [None], step
