"""A UP problem of the kinds utamp supports, written as PDDL text for utamp's parser.

UP's own ``PDDLWriter`` lists the initial state by asking the problem for the value of every
grounding of every fluent (``Problem.initial_values``): 168,000 fluent expressions and 6 s
for the paper's Task 1, 40× what planning it takes. This writer lists only what is true:
the explicitly set values, and the groundings of a fluent whose default is true.
"""

from __future__ import annotations

import itertools
import re
from dataclasses import dataclass, field
from typing import Any

from ..errors import UnsupportedFeature

_RESERVED = {"and", "or", "not", "imply", "either", "object", "define", "domain", "problem",
             "forall", "exists", "when", "increase", "decrease", "assign", "at", "over",
             "start", "end", "all", "total-cost", "number"}


class UPUnsupported(UnsupportedFeature):
    """A part of the UP problem this writer cannot express in utamp's PDDL fragment."""

    def __init__(self, what: str) -> None:
        super().__init__(f"the problem uses {what}, which utamp does not support",
                         "unified-planning problem")


@dataclass
class Names:
    """One namespace of PDDL names for the problem's items (types, fluents, actions,
    objects), each a valid, lower-case PDDL name, none a keyword, none twice."""

    taken: set[str] = field(default_factory=set)
    of: dict[tuple, str] = field(default_factory=dict)    # (kind, UP name) -> PDDL name
    item: dict[str, Any] = field(default_factory=dict)    # PDDL name -> item

    def __call__(self, thing: Any, name: str) -> str:
        """``thing``'s PDDL name; UP items are keyed by kind and name (UP hands out equal,
        not identical, objects for one item)."""
        key = (type(thing).__name__, name)
        if key in self.of:
            return self.of[key]
        base = re.sub(r"[^a-z0-9_-]", "_", name.lower()) or "x"
        if not base[0].isalpha():
            base = "x" + base
        if base in _RESERVED:
            base += "_"
        out, n = base, 1
        while out in self.taken:
            n += 1
            out = f"{base}_{n}"
        self.taken.add(out)
        self.of[key] = out
        self.item[out] = thing
        return out


@dataclass
class Written:
    domain: str
    problem: str
    names: Names


def _type(names: Names, t) -> str:
    return names(t, t.name) if t.is_user_type() else "object"


def _term(names: Names, node, params: dict[str, str]) -> str:
    if node.is_parameter_exp():
        return params[node.parameter().name]
    if node.is_object_exp():
        return names(node.object(), node.object().name)
    raise UPUnsupported(f"the term {node}")


def _atom(names: Names, node, params: dict[str, str]) -> str:
    f = node.fluent()
    if not f.type.is_bool_type():
        raise UPUnsupported(f"the non-Boolean fluent {f.name}")
    args = [_term(names, a, params) for a in node.args]
    return "(" + " ".join([names(f, f.name), *args]) + ")"


def _condition(names: Names, node, params: dict[str, str]) -> str:
    if node.is_and():
        return "(and " + " ".join(_condition(names, a, params) for a in node.args) + ")"
    if node.is_not():
        return f"(not {_condition(names, node.arg(0), params)})"
    if node.is_fluent_exp():
        return _atom(names, node, params)
    if node.is_equals():
        return ("(= " + " ".join(_term(names, a, params) for a in node.args) + ")")
    if node.is_bool_constant() and node.bool_constant_value():
        return "(and)"
    raise UPUnsupported(f"the condition {node}")


def _effect(names: Names, eff, params: dict[str, str]) -> str:
    if getattr(eff, "forall", ()):
        raise UPUnsupported("a forall effect")
    if not (eff.condition.is_bool_constant() and eff.condition.bool_constant_value()):
        raise UPUnsupported("a conditional effect")
    if not eff.is_assignment() or not eff.value.is_bool_constant():
        raise UPUnsupported(f"the effect {eff}")
    atom = _atom(names, eff.fluent, params)
    return atom if eff.value.bool_constant_value() else f"(not {atom})"


def write(problem) -> Written:
    """Domain and problem text for ``problem``, and the names that map the plan back."""
    names = Names()
    if getattr(problem, "quality_metrics", None):
        raise UPUnsupported("a quality metric")
    types = []
    for t in problem.user_types:
        parent = t.father.name if t.father is not None else None
        types.append(f"{names(t, t.name)} - "
                     f"{names(t.father, parent) if parent else 'object'}")
    preds = []
    for f in problem.fluents:
        if not f.type.is_bool_type():
            raise UPUnsupported(f"the non-Boolean fluent {f.name}")
        sig = " ".join(f"?p{i} - {_type(names, p.type)}" for i, p in enumerate(f.signature))
        preds.append(f"({names(f, f.name)}{' ' + sig if sig else ''})")
    actions = []
    for a in problem.actions:
        if not hasattr(a, "preconditions") or not hasattr(a, "effects"):
            raise UPUnsupported(f"the action {a.name}, not an instantaneous action")
        params = {p.name: f"?{names(p, a.name + '.' + p.name)}" for p in a.parameters}
        sig = " ".join(f"{params[p.name]} - {_type(names, p.type)}" for p in a.parameters)
        pre = " ".join(_condition(names, c, params) for c in a.preconditions)
        eff = " ".join(_effect(names, e, params) for e in a.effects)
        actions.append(f"  (:action {names(a, a.name)}\n    :parameters ({sig})\n"
                       f"    :precondition (and {pre})\n    :effect (and {eff}))")
    dname = names(problem, "d_" + (problem.name or "up"))
    # Every object is a constant of the domain, in the problem's order: UP does not keep
    # which objects were the domain's constants, and the order of objects is the order of
    # grounding, hence of the search's tie-breaking (a PDDL file read by UP's reader is
    # planned exactly as utamp plans the file).
    consts = " ".join(f"{names(o, o.name)} - {_type(names, o.type)}"
                      for o in problem.all_objects)
    domain = (f"(define (domain {dname})\n"
              "  (:requirements :strips :typing :negative-preconditions :equality)\n"
              f"  (:types {' '.join(types)})\n"
              + (f"  (:constants {consts})\n" if consts else "") +
              f"  (:predicates {' '.join(preds)})\n" + "\n".join(actions) + ")\n")
    init = []
    explicit = problem.explicit_initial_values
    for node, value in explicit.items():
        if not value.is_bool_constant():
            raise UPUnsupported(f"the initial value {node} := {value}")
        if value.bool_constant_value():
            init.append(_atom(names, node, {}))
    defaults = problem.fluents_defaults
    for f in problem.fluents:
        d = defaults.get(f)
        if d is None or not (d.is_bool_constant() and d.bool_constant_value()):
            continue
        # A fluent true by default: every grounding not explicitly set false.
        domains = [list(problem.objects(p.type)) for p in f.signature]
        for args in itertools.product(*domains):
            node = problem.environment.expression_manager.FluentExp(f, args)
            if node not in explicit:
                init.append(_atom(names, node, {}))
    goal = " ".join(_condition(names, g, {}) for g in problem.goals)
    pname = names("problem-name", "p_" + (problem.name or "up"))
    text = (f"(define (problem {pname})\n"
            f"  (:domain {dname})\n"
            f"  (:init {' '.join(init)})\n  (:goal (and {goal})))\n")
    return Written(domain, text, names)
