"""LAPKT's BFWS as a contender (utamp.bench.contenders.run_lapkt; the dev extra installs
lapkt and clingo): its plans are checked by VAL, its "no plan" is a status, not an error."""

from __future__ import annotations

from pathlib import Path

import pytest

from utamp.bench.contenders import CONTENDERS, lapkt_exe, run_lapkt, val_check
from utamp.examples.classic import blocksworld, domain_text

pytestmark = pytest.mark.skipif(lapkt_exe() is None, reason="lapkt is not installed "
                                "(pip install lapkt clingo; the dev extra has it)")


def _files(tmp_path: Path, problem: str) -> tuple[str, str]:
    d, p = tmp_path / "domain.pddl", tmp_path / "problem.pddl"
    d.write_text(domain_text("blocksworld"))
    p.write_text(problem)
    return str(d), str(p)


def test_bfws_plans_a_blocks_world_task_that_val_accepts(tmp_path):
    d, p = _files(tmp_path, blocksworld(6, 2))
    out = run_lapkt(d, p, 120)
    assert out["status"] == "solved", out
    assert out["plan"] and val_check(d, p, out["plan"])
    assert out["expanded"] is not None and out["ground_actions"] > 0


def test_no_plan_is_unsolvable_not_an_error(tmp_path):
    """A block on itself: relaxed-reachable (stack b1 b1), so the search runs out; and a
    goal no action adds: the grounder refuses it."""
    text = blocksworld(3, 1)
    head = text[:text.index("(:goal")]
    d, p = _files(tmp_path, head + "(:goal (and (on b1 b1))))\n")
    assert run_lapkt(d, p, 120)["status"] == "unsolvable"
    d2, p2 = tmp_path / "d2.pddl", tmp_path / "p2.pddl"
    d2.write_text("(define (domain t) (:requirements :strips) (:predicates (a) (b) (c))\n"
                  " (:action x :parameters () :precondition (a) :effect (and (b) (not (a)))))\n")
    p2.write_text("(define (problem t1) (:domain t) (:init (a)) (:goal (and (c))))\n")
    assert run_lapkt(str(d2), str(p2), 120)["status"] == "unsolvable"


def test_it_is_a_contender_of_utamp_bench():
    c = CONTENDERS["lapkt-bfws"]
    assert c.missing() is None and c.version()
