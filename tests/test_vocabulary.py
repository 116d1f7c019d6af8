"""The U-TAMP vocabulary against utamp.pddl, and the rule that no one else spells it."""

from __future__ import annotations

import ast
import re
from importlib import resources
from pathlib import Path

import pytest
from hypothesis import given
from hypothesis import strategies as st

from utamp.domains import vocabulary as V
from utamp.execution import solve_scene
from utamp.scene import load_scene, scene_path
from utamp.search import parse_domain
from utamp.search.plan import Step, as_steps

from .conftest import assert_plan_valid


@pytest.fixture(scope="module")
def domain():
    return parse_domain(resources.files("utamp.domains").joinpath("utamp.pddl").read_text())


@pytest.fixture(scope="module")
def full_domain():
    """The domain with every action, the arm's denials, the stricter kin test, the
    settle action (utamp.domains.domain_text) and the fixed objects of a round
    (utamp.domains.fix_picks)."""
    from utamp.domains import domain_text, fix_picks
    return parse_domain(fix_picks(domain_text("hybrid", denials=True, kin="base-or-top",
                                              settle=True)))


def test_every_predicate_has_a_builder_of_its_arity(full_domain):
    from utamp.domains import domain_text
    arm = dict(parse_domain(domain_text("hybrid", kin="arm")).predicates)
    assert V.PREDICATES == {**dict(full_domain.predicates), **arm}
    for pred, arity in V.PREDICATES.items():
        builder = getattr(V, pred.replace("-", "_"))
        args = [f"x{i}" for i in range(arity)]
        if pred == "grasp-free":
            fact = builder(*args[:3], tuple(args[3:]))
        else:
            fact = builder(*args)
        assert fact.pred == pred and fact.args == tuple(args)


def test_constants_are_the_domains(domain):
    assert set(domain.constants) == {*V.PARTS, V.HAND, V.AIR}


def test_every_action_has_roles_naming_its_parameters(domain):
    actions = {a.name: a for a in domain.actions}
    assert set(actions) == set(V.ACTIONS)
    for name, roles in V.ACTIONS.items():
        params = set(actions[name].params)
        named = [roles.obj, roles.support, *(roles.grasp or ()), *(roles.placement or ())]
        missing = [p for p in named if p not in params]
        assert not missing, f"{name}: roles name no parameter {missing}"
        assert all(p in V.PRIMITIVE_CHECKS for p in roles.primitives)
        # the moved object is held after a pick and no longer after a place (the domain)
        add = {(a.pred, a.args) for a in actions[name].add}
        if roles.picks:
            assert ("oc", ("in", "hand", roles.obj)) in add
        if roles.places:
            assert ("oc", ("in", "hand", "air")) in add


def test_steps_of_a_real_plan_read_by_role(tmp_path):
    """dinner-for-two's plan: each pick's grasp is one of the problem's isgrasp facts, each
    place puts down what the last pick took, and its object is the step's second word."""
    scene = load_scene(scene_path("dinner-for-two"))
    sol = solve_scene(scene)
    assert sol.solved
    assert_plan_valid(tmp_path, sol.task.domain, sol.task.problem, sol.plan)
    problem = sol.task.problem
    held = None
    for s in sol.steps:
        r = V.read_step(s.name, s.args)
        assert r.obj == s.args[0] and r.support == s.args[1]
        if r.roles.picks:
            assert str(V.isgrasp(*r.grasp)) in problem
            held = r.obj
        elif r.roles.places:
            assert held == r.obj
            held = None


def test_process_effects_come_from_the_domain():
    assert V.effects("cook", ("b", "m", "on")) == ([V.cooked("b")], [V.cleaned("b")])
    assert V.effects("clean", ("b", "d", "on")) == ([V.cleaned("b")], [])
    with pytest.raises(ValueError, match="not an action"):
        V.effects("fly", ())


def test_read_step_rejects_unknown_actions_and_wrong_arity():
    with pytest.raises(ValueError, match="not an action"):
        V.read_step("fly", ("a",))
    with pytest.raises(ValueError, match="takes"):
        V.read_step("clean", ("a",))


_NAME = st.text("abcdefgh0123456789-", min_size=1, max_size=8)


@given(st.sampled_from(sorted(V.PREDICATES)), st.lists(_NAME, max_size=6))
def test_fact_text_round_trip_and_tuple_identity(pred, args):
    f = V.Fact(pred, *args)
    assert V.Fact.parse(str(f)) == f
    assert f == (pred, *args) and hash(f) == hash((pred, *args))


@given(_NAME, st.lists(_NAME, max_size=6))
def test_step_text_round_trip(name, args):
    s = Step(name, tuple(args))
    assert Step.parse(str(s)) == s
    assert as_steps([str(s), "; cost = 1"]) == [s]


def _literals(tree: ast.AST):
    """String constants of a module, docstrings and ``__all__`` lists left out."""
    skip = set()
    for node in ast.walk(tree):
        body = getattr(node, "body", None)
        if isinstance(body, list) and body and isinstance(body[0], ast.Expr) \
                and isinstance(body[0].value, ast.Constant):
            skip.add(id(body[0].value))
        if isinstance(node, ast.Assign) and any(
                isinstance(t, ast.Name) and t.id == "__all__" for t in node.targets):
            skip.update(id(n) for n in ast.walk(node.value))
    for node in ast.walk(tree):
        if isinstance(node, ast.Constant) and isinstance(node.value, str) \
                and id(node) not in skip:
            yield node


def test_no_predicate_is_spelled_outside_the_vocabulary():
    """No string in the package names a U-TAMP predicate or writes one of its atoms, but in
    the vocabulary (and the .pddl); the classic benchmark generators have their own."""
    root = Path(V.__file__).resolve().parents[1]
    names = "|".join(map(re.escape, V.PREDICATES))
    atom = re.compile(rf"\(({names})[\s)]")
    found = []
    for path in sorted(root.rglob("*.py")):
        if path.name == "vocabulary.py" or "examples" in path.parts:
            continue
        for node in _literals(ast.parse(path.read_text())):
            if node.value in V.PREDICATES or atom.search(node.value):
                found.append(f"{path.relative_to(root)}:{node.lineno}: {node.value!r}")
    assert not found, "\n".join(found)
