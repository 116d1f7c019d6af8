"""utamp as a unified-planning engine: found by name, plans UP validates, UP's statuses."""

from __future__ import annotations

from pathlib import Path

import pytest

up = pytest.importorskip("unified_planning",
                         reason="UNTESTED: the UP engine (unified-planning is not installed)")

from unified_planning.engines import PlanGenerationResultStatus as Status  # noqa: E402
from unified_planning.engines import ValidationResultStatus  # noqa: E402
from unified_planning.exceptions import (  # noqa: E402
    UPNoSuitableEngineAvailableException,
    UPUsageError,
)
from unified_planning.io import PDDLReader, PDDLWriter  # noqa: E402
from unified_planning.shortcuts import (  # noqa: E402
    BoolType,
    Equals,
    Fluent,
    InstantaneousAction,
    IntType,
    Not,
    Object,
    OneshotPlanner,
    PlanValidator,
    Problem,
    UserType,
    get_environment,
)

import utamp.up  # noqa: E402,F401  (registers the engine)
from utamp.examples import classic  # noqa: E402

from .conftest import REFERENCE, assert_plan_valid  # noqa: E402

get_environment().credits_stream = None


def _check(problem, result, tmp_path: Path) -> None:
    """UP's own validator accepts the plan, and so do VAL and utamp's lifted validator on
    the PDDL UP writes for the problem (the plan is turned back into that PDDL's names)."""
    assert result.status == Status.SOLVED_SATISFICING, result
    with PlanValidator(problem_kind=problem.kind, plan_kind=result.plan.kind) as v:
        assert v.validate(problem, result.plan).status == ValidationResultStatus.VALID
    w = PDDLWriter(problem)
    domain, pddl_problem = w.get_domain(), w.get_problem()  # names exist once written
    lines = ["(" + " ".join([w.get_pddl_name(a.action)]
                            + [w.get_pddl_name(p.object()) for p in a.actual_parameters]) + ")"
             for a in result.plan.actions]
    assert_plan_valid(tmp_path, domain, pddl_problem, lines)


def _switches(n: int, reachable: bool = True) -> Problem:
    """Hierarchical types, a negative condition and an equality, with mixed-case names
    (UP keeps case, PDDL folds it)."""
    thing = UserType("Thing")
    lamp = UserType("Lamp", thing)
    on = Fluent("On", BoolType(), x=lamp)
    broken = Fluent("broken", BoolType(), x=lamp)
    linked = Fluent("linked", BoolType(), a=lamp, b=lamp)
    toggle = InstantaneousAction("Switch-On", a=lamp, b=lamp)
    a, b = toggle.parameters
    toggle.add_precondition(Not(on(a)))
    toggle.add_precondition(Not(broken(a)))
    toggle.add_precondition(Not(Equals(a, b)))
    toggle.add_precondition(linked(a, b))
    toggle.add_effect(on(a), True)
    toggle.add_effect(on(b), False)
    p = Problem("switches")
    for f in (on, broken, linked):
        p.add_fluent(f, default_initial_value=False)
    p.add_action(toggle)
    lamps = [Object(f"Lamp{i}", lamp) for i in range(n)]
    p.add_objects(lamps)
    for i in range(n):
        p.set_initial_value(linked(lamps[i], lamps[(i + 1) % n]), True)
    if not reachable:
        p.set_initial_value(broken(lamps[0]), True)
    p.add_goal(on(lamps[0]))
    p.add_goal(on(lamps[n // 2]))
    return p


def test_found_by_name_and_solves_a_problem_built_in_python(tmp_path):
    assert "utamp" in get_environment().factory.engines
    problem = _switches(6)
    with OneshotPlanner(name="utamp") as planner:
        assert planner.name == "utamp"
        result = planner.solve(problem)
    _check(problem, result, tmp_path)
    assert all(a.action in problem.actions for a in result.plan.actions)
    assert {o for a in result.plan.actions for o in (p.object() for p in a.actual_parameters)
            } <= set(problem.all_objects)


def test_params_reach_the_planner(tmp_path):
    problem = _switches(5)
    with OneshotPlanner(name="utamp", params={"encoding": "strips"}) as planner:
        result = planner.solve(problem)
    _check(problem, result, tmp_path)
    assert result.metrics["encoding"] == "strips"


def test_an_unreachable_goal_is_proven_unsolvable():
    with OneshotPlanner(name="utamp") as planner:
        result = planner.solve(_switches(6, reachable=False))
    assert result.status == Status.UNSOLVABLE_PROVEN and result.plan is None


def test_a_tiny_timeout_reports_timeout():
    reader = PDDLReader()
    problem = reader.parse_problem_string(classic.domain_text("visitall"),
                                          classic.visitall(9, 9, 2, 0.1, 4))
    with OneshotPlanner(name="utamp") as planner:
        result = planner.solve(problem, timeout=1e-4)
    assert result.status == Status.TIMEOUT and result.plan is None


@pytest.mark.parametrize("family,args", [("blocksworld", (8, 1)), ("gripper", (6,)),
                                         ("logistics", (3, 2, 6, 1, 3))])
def test_problems_read_through_ups_pddl_reader(family, args, tmp_path):
    problem = PDDLReader().parse_problem_string(classic.domain_text(family),
                                                getattr(classic, family)(*args))
    with OneshotPlanner(name="utamp") as planner:
        _check(problem, planner.solve(problem), tmp_path)


@pytest.mark.parametrize("name", ["support_1grasp", "container_nonmono"])
def test_utamp_reference_tasks_through_up(name, tmp_path):
    problem = PDDLReader().parse_problem(str(REFERENCE / "reference-domain.pddl"),
                                         str(REFERENCE / f"{name}.pddl"))
    with OneshotPlanner(name="utamp") as planner:
        _check(problem, planner.solve(problem), tmp_path)


def _numeric() -> Problem:
    counter = Fluent("count", IntType(0, 10))
    inc = InstantaneousAction("inc")
    inc.add_increase_effect(counter, 1)
    p = Problem("numeric")
    p.add_fluent(counter, default_initial_value=0)
    p.add_action(inc)
    p.add_goal(Equals(counter, 3))
    return p


def test_an_unsupported_kind_is_refused_with_ups_error():
    p = _numeric()
    assert not utamp.up.UtampPlanner.supports(p.kind)
    with OneshotPlanner(name="utamp") as planner:
        planner.error_on_failed_checks = True
        with pytest.raises(UPUsageError, match="utamp"):
            planner.solve(p)
    with pytest.raises(UPNoSuitableEngineAvailableException):
        factory = get_environment().factory
        saved = list(factory.preference_list)
        try:
            factory.preference_list = ["utamp"]
            OneshotPlanner(problem_kind=p.kind)
        finally:
            factory.preference_list = saved


def test_asked_by_name_for_an_unsupported_kind_it_warns_then_says_unsupported():
    """UP's convention for an engine picked by name: a warning, then the engine's verdict."""
    with OneshotPlanner(name="utamp") as planner:
        with pytest.warns(UserWarning, match="utamp"):
            result = planner.solve(_numeric())
    assert result.status == Status.UNSUPPORTED_PROBLEM and result.plan is None
    assert any("utamp:" in m.message for m in result.log_messages)


def test_selected_by_problem_kind_when_preferred():
    factory = get_environment().factory
    saved = list(factory.preference_list)
    try:
        factory.preference_list = ["utamp"]
        problem = _switches(4)
        with OneshotPlanner(problem_kind=problem.kind) as planner:
            assert planner.name == "utamp"
    finally:
        factory.preference_list = saved


@pytest.mark.parametrize("family,args", [("blocksworld", (12, 1)), ("logistics", (4, 2, 12, 2, 3)),
                                         ("visitall", (5, 5, 2, 0.1, 4))])
def test_read_through_up_it_plans_exactly_as_on_the_file(family, args, tmp_path):
    """The writer keeps the file's order of objects, facts and actions, so UP's problem is
    grounded and searched as the file is: the same plan, the same expansions."""
    from utamp.search import solve
    domain, problem_text = classic.domain_text(family), getattr(classic, family)(*args)
    direct = solve(domain, problem_text)
    problem = PDDLReader().parse_problem_string(domain, problem_text)
    with OneshotPlanner(name="utamp") as planner:
        result = planner.solve(problem)
    via = ["(" + " ".join([a.action.name] + [str(p) for p in a.actual_parameters]) + ")"
           for a in result.plan.actions]
    assert via == direct.plan
    assert int(result.metrics["expanded"]) == direct.stats["expanded"]
    _check(problem, result, tmp_path)        # and the plan is valid (VAL, lifted, UP)


def test_names_pddl_cannot_hold_are_renamed_and_mapped_back(tmp_path):
    """UP allows names PDDL does not (spaces, a leading digit, keywords, case variants)."""
    thing = UserType("thing")
    at = Fluent("at", BoolType(), x=thing)
    go = InstantaneousAction("go now", a=thing, b=thing)
    a, b = go.parameters
    go.add_precondition(at(a))
    go.add_precondition(Not(Equals(a, b)))
    go.add_effect(at(a), False)
    go.add_effect(at(b), True)
    p = Problem("names")
    p.add_fluent(at, default_initial_value=False)
    p.add_action(go)
    objs = [Object(n, thing) for n in ("and", "1st", "Room A", "room_a", "ROOM_A")]
    p.add_objects(objs)
    p.set_initial_value(at(objs[0]), True)
    p.add_goal(at(objs[4]))
    with OneshotPlanner(name="utamp") as planner:
        result = planner.solve(p)
    assert result.status == Status.SOLVED_SATISFICING
    with PlanValidator(problem_kind=p.kind, plan_kind=result.plan.kind) as v:
        assert v.validate(p, result.plan).status == ValidationResultStatus.VALID
    assert result.plan.actions[-1].actual_parameters[1].object() == objs[4]
