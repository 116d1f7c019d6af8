"""The finite-domain translation: FD's output.sas reproduced, mutex groups that hold in every
reachable state, and plans of the translated task that VAL accepts for the PDDL task."""

from __future__ import annotations

import gzip
import re
from itertools import product
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from utamp.search import fact_groups as fg
from utamp.search import solve
from utamp.search.fdr import translate
from utamp.search.ground import ground_actions
from utamp.search.invariants import InvariantFinder
from utamp.search.pddl import load, parse_domain, parse_problem
from utamp.search.sas import read_sas
from utamp.search.solve import solve_task

from .conftest import assert_agrees_with_bfs, assert_plan_valid, sized
from .strategies import _render, bfs, strips_tasks

DATA = Path(__file__).parent / "data" / "fdr"
REFERENCE = Path(__file__).parent / "data" / "reference"
MIDSTATE = Path(__file__).parents[1] / "bench" / "tasks" / "dinner-midstate"
# tasks whose PDDL lives elsewhere in the repository; the others sit beside their output.sas
ELSEWHERE = {"dinner-midstate": (MIDSTATE / "domain.pddl", MIDSTATE / "problem.pddl"),
             **{t: (REFERENCE / "reference-domain.pddl", REFERENCE / f"{t}.pddl")
                for t in ("container_nonmono", "hybrid_dinner_mini")}}
TASKS = sorted(d.name for d in DATA.iterdir() if (d / "output.sas.gz").exists())
SETTINGS = settings(max_examples=sized(150), deadline=None,
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])


def _files(name: str) -> tuple[Path, Path]:
    return ELSEWHERE.get(name, (DATA / name / "domain.pddl", DATA / name / "problem.pddl"))


def _norm(text: str) -> str:
    return re.sub(r"^var\d+$", "var", text, flags=re.M)  # FD numbers its variable names


@pytest.mark.parametrize("name", TASKS)
def test_output_sas_is_fast_downwards(name):
    """The whole file FD 26.6's translator wrote for the task (tests/data/fdr/), byte for
    byte but for the variables' names: variables, values, mutex groups, initial state, goal
    and every operator in FD's order. The tasks cover type hierarchies, constants, a
    variable glued to a predicate name, negative preconditions multiplied out over a
    variable's values, a negative goal, a delete FD writes as a conditional effect (rooms),
    and the U-TAMP domains."""
    dom, prob = load(*_files(name))
    ours = translate(dom, ground_actions(dom, prob)).sas_text()
    fds = gzip.decompress((DATA / name / "output.sas.gz").read_bytes()).decode()
    assert _norm(ours) == _norm(fds)


@pytest.mark.parametrize("name", ["ferry", "logistics-12", "visitall-7", "dinner-midstate",
                                  "hybrid_dinner_mini"])
def test_search_on_our_translation_equals_search_on_fds(name, tmp_path):
    """Same task, same search: the expansion count and plan match utamp's search on FD's
    own file (which tests/test_fd_exact.py ties to FD's search)."""
    fds = tmp_path / "output.sas"
    fds.write_bytes(gzip.decompress((DATA / name / "output.sas.gz").read_bytes()))
    theirs = solve_task(read_sas(fds))
    ours = solve(*_files(name), encoding="fdr")
    assert ours.status == theirs.status == "solved"
    assert ours.stats["expanded"] == theirs.stats["expanded"]
    assert ours.stats["evaluated"] == theirs.stats["evaluated"]
    assert [p.strip("()") for p in ours.plan] == [p.strip("()") for p in theirs.plan]
    assert_plan_valid(tmp_path, *_files(name), ours.plan)


def test_conditional_effects_fall_back_to_strips(tmp_path):
    """rooms' "forget" deletes an atom it does not require, on a many-valued variable: FD
    writes a conditional effect, which utamp's search does not run; solve says so and
    searches the STRIPS encoding, whose plans are just as valid."""
    res = solve(*_files("rooms"))
    assert res.solved
    assert res.stats["encoding"] == "strips"
    assert "conditional effects" in res.stats["encoding_note"]
    assert_plan_valid(tmp_path, *_files("rooms"), res.plan)


def test_dinner_midstate_needs_no_more_expansions_than_fd(tmp_path):
    """The replan the STRIPS encoding times out on (461k expansions): FD needs 7,362."""
    res = solve(*_files("dinner-midstate"), encoding="fdr", time_limit=60)
    assert res.solved
    assert res.stats["expanded"] <= 7362
    assert_plan_valid(tmp_path, *_files("dinner-midstate"), res.plan)


# ---- random tasks: mutex groups hold, plans valid, unsolvable stays unsolvable ----------


@st.composite
def transition_tasks(draw):
    """Tasks with the move-like actions that make invariants (delete a precondition, add an
    atom of the same predicate elsewhere), mixed with arbitrary ones."""
    n_obj = draw(st.integers(1, 3))
    objects = tuple(f"o{i}" for i in range(n_obj))
    predicates = (("at", 2), ("free", 1), ("p", 1))
    actions = []
    for a in range(draw(st.integers(1, 4))):
        kind = draw(st.sampled_from(["move", "take", "any"]))
        if kind == "move":   # at(x, y) -> at(x, z)
            pre = [(False, "at", (0, 1))]
            if draw(st.booleans()):
                pre.append((draw(st.booleans()), "free", (2,)))
            actions.append((f"a{a}", 3, tuple(pre), ((1, 2),) if draw(st.booleans()) else (),
                            (("at", (0, 2)),), (("at", (0, 1)),)))
        elif kind == "take":  # free(y), at(x, y) -> p(x), not free(y)
            actions.append((f"a{a}", 2, ((False, "free", (1,)), (False, "at", (0, 1))), (),
                            (("p", (0,)),), (("free", (1,)), ("at", (0, 1)))))
        else:
            pred, ar = draw(st.sampled_from(predicates))
            args = tuple(draw(st.integers(0, 1)) for _ in range(ar))
            pre_pred, pre_ar = draw(st.sampled_from(predicates))
            pargs = tuple(draw(st.integers(0, 1)) for _ in range(pre_ar))
            actions.append((f"a{a}", 2, ((draw(st.booleans()), pre_pred, pargs),), (),
                            ((pred, args),), ()))
    atoms = [(p, args) for p, ar in predicates for args in product(objects, repeat=ar)]
    init = set()
    for x in objects:  # each thing at one place (or none)
        y = draw(st.sampled_from([*objects, None]))
        if y is not None:
            init.add(("at", (x, y)))
    init |= {a for a in atoms if a[0] != "at" and draw(st.booleans())}
    goal = tuple((draw(st.integers(0, 5)) == 0, draw(st.sampled_from(atoms)))
                 for _ in range(draw(st.integers(1, 2))))
    return _render(objects, predicates, tuple(actions), frozenset(init), goal)


def _groups(task):
    dom = parse_domain(task.domain)
    prob = parse_problem(task.problem, dom)
    g = ground_actions(dom, prob)
    invs, _ = InvariantFinder(dom, fg.never_equal(g)).find()
    groups = fg.instantiate(invs, g)

    def atom(f):
        return (g.fluent_preds[g.fact_pred[f]],
                tuple(g.objects[a] for a in g.fact_args[f] if a >= 0))
    return [[atom(f) for f in grp] for grp in groups]


@SETTINGS
@given(st.one_of(transition_tasks(), strips_tasks()))
def test_every_mutex_group_holds_in_every_reachable_state(task):
    groups = _groups(task)
    _, states = bfs(task)
    for s in states:
        for grp in groups:
            assert sum(a in s for a in grp) <= 1, (grp, sorted(s))


@SETTINGS
@given(transition_tasks())
def test_finite_domain_plans_valid_and_unsolvable_agrees_with_bfs(task):
    solvable, _ = bfs(task)
    assert_agrees_with_bfs(task, solve(task.domain, task.problem, encoding="fdr"), solvable)


def test_transition_tasks_do_find_invariants():
    """The mutex property test is not vacuous: on a move-like domain the invariant that a
    thing is at one place at most is found, and it becomes a many-valued variable."""
    task = _render(("o0", "o1", "o2"), (("at", 2), ("free", 1), ("p", 1)),
                   (("a0", 3, ((False, "at", (0, 1)),), ((1, 2),), (("at", (0, 2)),),
                     (("at", (0, 1)),)),),
                   frozenset({("at", ("o0", "o1"))}), ((False, ("at", ("o0", "o2"))),))
    groups = _groups(task)
    assert [("at", ("o0", "o0")), ("at", ("o0", "o1")), ("at", ("o0", "o2"))] in \
        [sorted(grp) for grp in groups]
    dom = parse_domain(task.domain)
    t = translate(dom, ground_actions(dom, parse_problem(task.problem, dom)))
    assert max(t.ranges) == 3  # at(o0, ·): o0, o1, o2 (no "none of those": never empty)


@pytest.mark.parametrize("name", TASKS)
def test_dense_and_sparse_variable_orders_agree(name):
    """The kernel's order (dense causal graph) and the one kept for tasks with too many
    variables for a dense matrix (dictionaries) are the same order."""
    from utamp.search import fdr
    from utamp.search import fdr_kernels as K
    dom, prob = load(*_files(name))
    g = ground_actions(dom, prob)
    t = fdr.translate(dom, g, reorder=False)  # the task just before ordering
    goal_vars = set(t.goal[:, 0].tolist())
    i64 = np.int64      # the kernels take int64 arrays (fdr.py converts, as here)
    w = K.causal_weights(t.prv_ptr.astype(i64), t.prv.astype(i64), t.eff_ptr.astype(i64),
                         t.eff.astype(i64), t.n_vars)
    is_goal = np.zeros(t.n_vars, dtype=np.bool_)
    is_goal[list(goal_vars)] = True
    assert K.variable_order(w, is_goal).tolist() == fdr._order_by_causal_graph(t, goal_vars)
