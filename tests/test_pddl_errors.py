"""Every bad-input class: the exit code, and a message naming file:line:col and the problem."""

from __future__ import annotations

import re

import pytest

from utamp.cli import main

from .conftest import assert_plan_valid

DOMAIN = """(define (domain d)
  (:requirements :strips :typing)
  (:types block)
  (:constants table - block)
  (:predicates (on ?x ?y - block) (clear ?x - block))
  (:action move
    :parameters (?x ?y - block)
    :precondition (and (clear ?x) (clear ?y))
    :effect (and (on ?x ?y) (not (clear ?y)))))
"""
PROBLEM = """(define (problem p) (:domain d)
  (:objects a b - block)
  (:init (clear a) (clear b))
  (:goal (on a b)))
"""


def run(tmp_path, capsys, domain=DOMAIN, problem=PROBLEM, binary=None):
    d, p = tmp_path / "domain.pddl", tmp_path / "problem.pddl"
    d.write_text(domain) if binary != "domain" else d.write_bytes(domain)
    p.write_text(problem)
    code = main(["plan", str(d), str(p), "--quiet", "--plan-file", str(tmp_path / "out.plan")])
    err = capsys.readouterr().err
    assert not (tmp_path / "out.plan").exists(), "nothing may be written on bad input"
    assert "Traceback" not in err
    return code, err


def test_good_input_plans(tmp_path, capsys):
    d, p = tmp_path / "domain.pddl", tmp_path / "problem.pddl"
    d.write_text(DOMAIN)
    p.write_text(PROBLEM)
    assert main(["plan", str(d), str(p), "--quiet"]) == 0
    out = capsys.readouterr().out
    assert "(move a b)" in out
    assert_plan_valid(tmp_path, d, p, out.strip().splitlines()[:-1])


def _where(err, name, line, col):
    m = re.search(rf"{re.escape(name)}:(\d+):(\d+): ", err)
    assert m, err
    assert (int(m.group(1)), int(m.group(2))) == (line, col), err


def _pos(text, anchor, nth=0):
    """(line, col) where the ``nth`` occurrence of ``anchor`` starts in ``text``."""
    i = -1
    for _ in range(nth + 1):
        i = text.index(anchor, i + 1)
    return text.count("\n", 0, i) + 1, i - text.rfind("\n", 0, i)


# (edit, anchor the message must point at, which occurrence, message)
DOMAIN_ERRORS = [
    (("(clear ?x - block))", "(clear ?x - block)"), "(define", 0, "'(' is never closed"),
    (("(not (clear ?y)))))", "(not (clear ?y))))))"), None, 0, "')' without a matching"),
    (("(and (clear ?x) (clear ?y))", "(and (clr ?x) (clear ?y))"), "(clr", 0,
     "unknown predicate 'clr'"),
    (("(?x ?y - block)", "(?x ?y - brick)"), "brick", 0, "unknown type 'brick'"),
    (("(on ?x ?y)", "(on ?x)"), "(on ?x)", 0, "wrong arity for 'on': expected 2"),
    (("(clear ?y))\n    :effect", "(clear ?z))\n    :effect"), "?z", 0,
     "undeclared variable '?z'"),
    (("(:action move", "(:action move :parameters () :effect (clear table))\n  (:action move"),
     "(:action move", 1, "duplicate action 'move'"),
    (("(:requirements :strips :typing)", "(:requirements :strips :typing :flying)"),
     ":flying", 0, "unknown requirement ':flying'"),
    (("(domain d)", "(problem d)"), "(problem d)", 0, "expected a domain file, found a problem"),
]


@pytest.mark.parametrize("edit,anchor,nth,message", DOMAIN_ERRORS)
def test_malformed_domain(tmp_path, capsys, edit, anchor, nth, message):
    bad = DOMAIN.replace(*edit)
    assert bad != DOMAIN
    code, err = run(tmp_path, capsys, domain=bad)
    assert code == 31, err
    if anchor is None:  # the stray ')' is the very last character
        line, col = bad.count("\n", 0, bad.rindex(")")) + 1, len(bad.rstrip().split("\n")[-1])
    else:
        line, col = _pos(bad, anchor, nth)
    assert message in err
    _where(err, "domain.pddl", line, col)


PROBLEM_ERRORS = [
    (("(:domain d)", "(:domain other)"), "other", "for domain 'other'"),
    (("(clear b))", "(clear c))"), "c))", "undeclared object or constant 'c'"),
    (("(on a b)", "(on a b a)"), "(on a b a)", "wrong arity"),
    (("(:objects a b - block)", "(:objects a a - block)"), "a - block", "duplicate object 'a'"),
    (("(:objects a b - block)", "(:objects a b - stone)"), "stone", "unknown type 'stone'"),
]


@pytest.mark.parametrize("edit,anchor,message", PROBLEM_ERRORS)
def test_malformed_problem(tmp_path, capsys, edit, anchor, message):
    bad = PROBLEM.replace(*edit)
    assert bad != PROBLEM
    code, err = run(tmp_path, capsys, problem=bad)
    assert code == 31, err
    assert message in err
    _where(err, "problem.pddl", *_pos(bad, anchor))


def test_empty_file(tmp_path, capsys):
    code, err = run(tmp_path, capsys, domain="  ; only a comment\n")
    assert code == 31 and "empty file" in err


def test_binary_junk(tmp_path, capsys):
    code, err = run(tmp_path, capsys, domain=b"\x7fELF\x02\x01\x00\x00\xff\xfe", binary="domain")
    assert code == 31 and "binary" in err


def test_missing_file(tmp_path, capsys):
    code = main(["plan", str(tmp_path / "nope.pddl"), str(tmp_path / "nope2.pddl"), "--quiet"])
    assert code == 31
    assert "cannot read file" in capsys.readouterr().err


@pytest.mark.parametrize("edit,feature,line", [
    (("(and (on ?x ?y) (not (clear ?y)))", "(when (clear ?x) (on ?x ?y))"),
     "conditional effects (when)", 9),
    (("(and (clear ?x) (clear ?y))", "(forall (?z - block) (clear ?z))"),
     "universal quantification (forall)", 8),
    (("(and (clear ?x) (clear ?y))", "(or (clear ?x) (clear ?y))"),
     "disjunctive preconditions (or)", 8),
    (("(and (clear ?x) (clear ?y))", "(exists (?z - block) (clear ?z))"),
     "existential preconditions (exists)", 8),
    (("(:requirements :strips :typing)", "(:requirements :strips :action-costs)"),
     "requirement :action-costs", 2),
    (("(:requirements :strips :typing)", "(:requirements :strips :typing)\n  "
      "(:functions (total-cost))"), "numeric fluents (:functions)", 3),
    (("(:action move", "(:derived (clear ?x - block) (on ?x ?x))\n  (:action move"),
     "derived predicates", 6),
    (("(:action move", "(:durative-action fly :parameters ())\n  (:action move"),
     "durative actions", 6),
    (("(and (on ?x ?y) (not (clear ?y)))", "(and (on ?x ?y) (increase (total-cost) 1))"),
     "numeric effects", 9),
])
def test_unsupported_features_named(tmp_path, capsys, edit, feature, line):
    bad = DOMAIN.replace(*edit)
    assert bad != DOMAIN
    code, err = run(tmp_path, capsys, domain=bad)
    assert code == 34, err
    assert f"unsupported PDDL feature: {feature}" in err
    m = re.search(r"domain\.pddl:(\d+):\d+: ", err)
    assert m and int(m.group(1)) == line, err


def test_unsupported_metric_in_problem(tmp_path, capsys):
    code, err = run(tmp_path, capsys, problem=PROBLEM.replace(
        "(:goal (on a b)))", "(:goal (on a b)) (:metric minimize (total-cost)))"))
    assert code == 34 and "plan metrics" in err


def test_missing_requirement_is_a_warning_not_silence(tmp_path, capsys):
    dom = DOMAIN.replace("(and (clear ?x) (clear ?y))", "(and (clear ?x) (not (on ?x ?y)))")
    (tmp_path / "d.pddl").write_text(dom)
    (tmp_path / "p.pddl").write_text(PROBLEM)
    code = main(["plan", str(tmp_path / "d.pddl"), str(tmp_path / "p.pddl"), "--quiet"])
    cap = capsys.readouterr()
    err = cap.err
    assert code == 0
    assert_plan_valid(tmp_path, tmp_path / "d.pddl", tmp_path / "p.pddl",
                      cap.out.strip().splitlines()[:-1])
    assert "warning: negative condition but :requirements lacks :negative-preconditions" in err
