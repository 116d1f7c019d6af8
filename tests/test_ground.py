"""Grounding: reachability, static and negative conditions, types, pruning, FD's op order."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from utamp.search import solve
from utamp.search.ground import ground
from utamp.search.heuristic import relaxation_adds
from utamp.search.pddl import load

from .conftest import REFERENCE, assert_plan_valid, sized


def _ground(domain: str, problem: str):
    return ground(*load(domain, problem))


def test_reference_reachable_counts_match_fast_downward():
    """Relaxed reachability finds FD's translator operators; pruning keeps at most as many."""
    for name, fd_count in [("support", 138720), ("support_1grasp", 5704),
                           ("hybrid_dinner_mini", 12944), ("container_nonmono", 144)]:
        g = ground(*load(REFERENCE / "reference-domain.pddl", REFERENCE / f"{name}.pddl"))
        assert g.n_ops <= fd_count, name
        if name == "container_nonmono":  # FD's count is after its relevance analysis
            assert g.stats["pruning"]["after_relevance"] == fd_count
        elif name == "hybrid_dinner_mini":
            # reachable also are clean/cook of tur1 and air, which FD's relevance analysis
            # drops before counting; ours drops them too (after_relevance)
            assert g.stats["reachable_actions"] == fd_count + 4
            names = {g.op_name(i) for i in range(g.n_ops)}
            assert not any(n.startswith(("(clean tur1", "(cook air")) for n in names)
        else:
            assert g.stats["reachable_actions"] == fd_count, name


def test_duplicate_operators_are_merged():
    g = ground(*load(REFERENCE / "reference-domain.pddl", REFERENCE / "container_nonmono.pddl"))
    assert g.stats["pruning"]["after_relevance"] == 144
    assert g.n_ops == 24  # the 3! orderings of Pick-space's free sides are one operator
    sigs = {(tuple(g.op_facts(i)[0]), tuple(g.op_facts(i)[1]), tuple(g.op_facts(i)[2]))
            for i in range(g.n_ops)}
    assert len(sigs) == g.n_ops


DOM = """(define (domain t) (:requirements :strips :typing :negative-preconditions :equality)
  (:types box ball - thing  red - ball place)
  (:constants home - place)
  (:predicates (at ?x - thing ?p - place) (blocked ?p - place) (lit ?p - place)
               (link ?a ?b - place))
  (:action go :parameters (?x - (either box red) ?a ?b - place)
    :precondition (and (at ?x ?a) (link ?a ?b) (not (blocked ?b)) (not (lit ?b))
                       (not (= ?a ?b)))
    :effect (and (at ?x ?b) (not (at ?x ?a))))
  (:action light :parameters (?r - red ?p - place) :precondition (at ?r ?p)
    :effect (lit ?p)))"""


def test_types_either_constants_and_negative_conditions(tmp_path):
    prob = """(define (problem q) (:domain t) (:objects r1 - red g1 - ball b1 - box p1 p2 - place)
      (:init (at r1 home) (at g1 home) (at b1 p1) (link home p1) (link p1 p2) (link p1 home)
             (link home home) (blocked p2))
      (:goal (and (at r1 p1) (at b1 home) (not (lit home)))))"""
    g = _ground(DOM, prob)
    names = [g.op_name(i) for i in range(g.n_ops)]
    assert not any(" g1 " in n for n in names), "g1 is a ball, not red: no either match"
    assert not any(n.endswith("home home)") for n in names), "(not (= ?a ?b)) filters"
    assert not any(" p2)" in n and n.startswith("(go") for n in names), "static blocked"
    assert "(not (lit home))" in g.facts, "a fluent negative condition gets a complement"
    assert not any(f.startswith("(not (blocked") for f in g.facts), "static: no complement"
    res = solve(DOM, prob)
    assert res.solved
    assert_plan_valid(tmp_path, DOM, prob, res.plan)


def test_goal_relevance_prunes_operators():
    prob = """(define (problem q) (:domain t) (:objects r1 - red b1 - box p1 p2 - place)
      (:init (at r1 home) (at b1 p1) (link home p1) (link p1 home) (link p2 p1))
      (:goal (at b1 home)))"""
    g = _ground(DOM, prob)
    assert all("b1" in g.op_name(i) for i in range(g.n_ops)), "moving r1 is irrelevant"


def test_operators_sorted_by_name_like_fast_downward():
    g = ground(*load(REFERENCE / "reference-domain.pddl", REFERENCE / "hybrid_dinner_mini.pddl"))
    names = [g.op_name(i) for i in range(g.n_ops)]
    assert names == sorted(names)


def test_relaxed_unsolvable_needs_no_search():
    g = ground(*load(REFERENCE / "reference-domain.pddl", REFERENCE / "container_blocked.pddl"))
    assert g.relaxed_unsolvable


def test_static_goal_false_is_unsolvable():
    prob = """(define (problem q) (:domain t) (:objects r1 - red p1 - place)
      (:init (at r1 home)) (:goal (and (link home p1))))"""
    assert solve(DOM, prob).status == "unsolvable"


def test_case_insensitive_names(tmp_path):
    dom = DOM.replace("(:action go", "(:ACTION Go").replace("(at ?x ?b)", "(AT ?X ?b)")
    prob = """(DEFINE (PROBLEM q) (:DOMAIN T) (:OBJECTS R1 - Red P1 - PLACE)
      (:INIT (at r1 HOME) (LINK home p1)) (:GOAL (At R1 P1)))"""
    res = solve(dom, prob)
    assert res.solved and res.plan == ["(go r1 home p1)"]
    assert_plan_valid(tmp_path, dom, prob, res.plan)


@pytest.mark.parametrize("npre_dominator", [0, 1])
def test_dominated_unary_operators_dropped_from_the_relaxation(npre_dominator):
    pre = "(a)" if npre_dominator else ""
    dom = f"""(define (domain u) (:requirements :strips) (:predicates (a) (b) (c) (g) (h))
      (:action small :parameters () :precondition (and {pre}) :effect (g))
      (:action big :parameters () :precondition (and (a) (b)) :effect (and (g) (c)))
      (:action last :parameters () :precondition (and (g) (c)) :effect (and (a)))
      (:action again :parameters () :precondition (and (a) (b)) :effect (and (h) (g)))
      (:action reset :parameters () :precondition (c) :effect (and (not (a)) (not (b)))))"""
    prob = "(define (problem p) (:domain u) (:init (a) (b)) (:goal (and (g) (c) (a) (h))))"
    g = _ground(dom, prob)
    ptr, idx = relaxation_adds(g)
    kept = {g.op_name(o): sorted(g.facts[f] for f in idx[ptr[o]:ptr[o + 1]])
            for o in range(g.n_ops)}
    # operators in name order: again, big, last, small ("reset" adds nothing: pruned)
    assert kept["(small)"] == ["(g)"]
    assert kept["(again)"] == ["(h)"], "its (g) is reached by small from fewer preconditions"
    assert kept["(big)"] == ["(c)"], "its (g) repeats again's (g) exactly"
    assert kept["(last)"] == ["(a)"]


@settings(max_examples=sized(60), deadline=None)
@given(st.integers(1, 200), st.integers(1, 8), st.integers(0, 6), st.integers(0, 2**32 - 1))
def test_the_first_of_equal_operators_by_hash_is_the_first_by_sorting(n, width, values, seed):
    """Duplicate operators found by hashing their (pre, add, del) rows keep the same
    operators as sorting the rows column by column, the exact method."""
    import numpy as np

    from utamp.search.prune_kernels import first_of_equal_ops
    from utamp.search.task import csr_from_padded, csr_to_padded
    rng = np.random.default_rng(seed)
    mats = [rng.integers(-1, values + 1, size=(n, width)) for _ in range(3)]
    again = rng.integers(0, n, size=n // 2)
    mats = [np.concatenate([m, m[again]]) for m in mats]                 # some repeated
    csrs = [csr_from_padded(m) for m in mats]
    got = first_of_equal_ops(*(np.ascontiguousarray(a, dtype=np.int32)
                               for c in csrs for a in c))
    sig = np.concatenate([csr_to_padded(*c) for c in csrs], axis=1)
    order = np.lexsort(sig.T[::-1])                  # the exact method: sort, keep firsts
    srt = sig[order]
    starts = np.ones(sig.shape[0], dtype=bool)
    starts[1:] = (srt[1:] != srt[:-1]).any(axis=1)
    assert np.array_equal(got, np.sort(order[starts]))
    assert len({tuple(r) for r in sig}) == len(got)


@settings(max_examples=sized(40), deadline=None)
@given(st.integers(0, 3000), st.integers(0, 6), st.integers(0, 2**32 - 1))
def test_rows_selected_by_the_kernel_are_numpys(n, width, seed):
    """csr_select_rows: the kernel (int32, over 1,024 rows) keeps what numpy keeps."""
    import numpy as np

    from utamp.search.prune_kernels import select_rows
    from utamp.search.task import csr_from_padded
    rng = np.random.default_rng(seed)
    ptr, idx = csr_from_padded(rng.integers(-1, 50, size=(n, width)))
    rows = rng.permutation(n)[: rng.integers(0, n + 1)] if n else np.zeros(0, np.int64)
    nptr, nidx = select_rows(ptr, idx, rows.astype(np.int64))
    assert nptr.dtype == np.int32 and nidx.dtype == np.int32
    want = [idx[ptr[r]:ptr[r + 1]].tolist() for r in rows]
    assert [nidx[nptr[k]:nptr[k + 1]].tolist() for k in range(len(rows))] == want
