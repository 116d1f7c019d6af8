"""PDDL front end: STRIPS with typing, negative preconditions, equality and constants.

``parse_domain`` / ``parse_problem`` turn text into small frozen dataclasses and check every
name on the way, so later stages (grounding, validation) may trust their input. Anything outside
the supported fragment raises :class:`UnsupportedFeature` naming the feature and its position;
anything malformed raises :class:`PDDLError` with ``file:line:col``.
"""

from __future__ import annotations

import sys
from dataclasses import dataclass
from pathlib import Path

from ..errors import PDDLError, UnsupportedFeature
from .sexpr import FlatLst, Lst, Node, Sym, parse_sexpr

SUPPORTED_REQUIREMENTS = frozenset({":strips", ":typing", ":negative-preconditions", ":equality"})
UNSUPPORTED_REQUIREMENTS = frozenset({
    ":adl", ":conditional-effects", ":universal-preconditions", ":existential-preconditions",
    ":quantified-preconditions", ":disjunctive-preconditions", ":action-costs",
    ":numeric-fluents", ":fluents", ":object-fluents", ":durative-actions",
    ":duration-inequalities", ":continuous-effects", ":derived-predicates",
    ":timed-initial-literals", ":preferences", ":constraints", ":time",
})
# Keywords that start a formula utamp does not support, with the feature they belong to.
UNSUPPORTED_FORMULAS = {
    "or": "disjunctive preconditions (or)",
    "imply": "disjunctive preconditions (imply)",
    "exists": "existential preconditions (exists)",
    "forall": "universal quantification (forall)",
    "when": "conditional effects (when)",
    "increase": "numeric effects / action costs (increase)",
    "decrease": "numeric effects (decrease)",
    "assign": "numeric effects (assign)",
    "scale-up": "numeric effects (scale-up)",
    "scale-down": "numeric effects (scale-down)",
    "<": "numeric comparisons (<)", ">": "numeric comparisons (>)",
    "<=": "numeric comparisons (<=)", ">=": "numeric comparisons (>=)",
    "preference": "preferences",
}
UNSUPPORTED_SECTIONS = {
    ":functions": "numeric fluents (:functions)",
    ":derived": "derived predicates (:derived)",
    ":durative-action": "durative actions (:durative-action)",
    ":constraints": "state trajectory constraints (:constraints)",
    ":metric": "plan metrics (:metric)",
    ":timed-initial-literals": "timed initial literals",
}


@dataclass(frozen=True, slots=True)
class Atom:
    """``pred(args)``; an argument starting with ``?`` is a variable, else an object name."""

    pred: str
    args: tuple[str, ...]

    def __str__(self) -> str:
        return "(" + " ".join((self.pred, *self.args)) + ")"


@dataclass(frozen=True, slots=True)
class Literal:
    atom: Atom
    negated: bool = False

    def __str__(self) -> str:
        return f"(not {self.atom})" if self.negated else str(self.atom)


@dataclass(frozen=True, slots=True)
class Action:
    name: str
    params: tuple[str, ...]            # variable names, "?x"
    param_types: tuple[frozenset, ...]  # per parameter: the admissible types (either)
    pre: tuple[Literal, ...]           # includes equality literals, pred "="
    add: tuple[Atom, ...]
    delete: tuple[Atom, ...]
    line: int


@dataclass(frozen=True)
class Domain:
    name: str
    requirements: frozenset
    supertypes: dict          # type -> frozenset of itself and all its ancestors
    constants: dict           # name -> frozenset of types (with ancestors)
    predicates: dict          # name -> arity
    actions: tuple[Action, ...]
    path: str

    def action(self, name: str) -> Action | None:
        for a in self.actions:
            if a.name == name:
                return a
        return None


@dataclass(frozen=True)
class Problem:
    name: str
    domain_name: str
    objects: dict             # name -> frozenset of types (with ancestors); domain constants too
    object_order: tuple[str, ...]  # constants first, then problem objects, as declared
    init: frozenset           # ground Atoms
    goal: tuple[Literal, ...]
    path: str


# --------------------------------------------------------------------------------------------
# helpers


def _read(source: str | Path) -> tuple[str, str]:
    """Accept a path or PDDL text; return (text, name used in messages)."""
    if isinstance(source, Path) or ("(" not in source and len(source) < 4096):
        path = Path(source)
        try:
            data = path.read_bytes()
        except OSError as exc:
            raise PDDLError(f"cannot read file: {exc.strerror}", str(path)) from None
        # bytes that are not UTF-8 become U+FFFD: harmless in a comment (FD reads them
        # there), an error naming their position anywhere else (parse_sexpr)
        return data.decode("utf-8", errors="replace"), str(path)
    return source, "<string>"


class _Ctx:
    """Where we are, for messages, and the warnings gathered so far."""

    def __init__(self, path: str):
        self.path = path

    def err(self, node: Node | None, msg: str) -> PDDLError:
        line, col = (node.line, node.col) if node is not None else (0, 0)
        return PDDLError(msg, self.path, line, col)

    def unsupported(self, node: Node, feature: str) -> UnsupportedFeature:
        return UnsupportedFeature(f"unsupported PDDL feature: {feature}", self.path,
                                  node.line, node.col)

    def warn(self, node: Node, msg: str) -> None:
        print(f"{self.path}:{node.line}:{node.col}: warning: {msg}", file=sys.stderr)


def _sym(ctx: _Ctx, node: Node, what: str) -> str:
    if not isinstance(node, Sym):
        raise ctx.err(node, f"expected {what}, found a parenthesised list")
    return node.text


def _lst(ctx: _Ctx, node: Node, what: str) -> Lst:
    if not isinstance(node, Lst):
        raise ctx.err(node, f"expected {what} in parentheses, found {node.text!r}")
    return node


def _typed_list(ctx: _Ctx, items: tuple, known_types: dict | None, variables: bool
                ) -> list[tuple[Sym, tuple[str, ...]]]:
    """``a b - t c - (either u v) d`` -> [(a,(t,)), (b,(t,)), (c,(u,v)), (d,("object",))]."""
    out: list[tuple[Sym, tuple[str, ...]]] = []
    pending: list[Sym] = []
    i = 0
    while i < len(items):
        it = items[i]
        if isinstance(it, Sym) and it.text == "-":
            if i + 1 >= len(items):
                raise ctx.err(it, "'-' must be followed by a type")
            if not pending:
                raise ctx.err(it, "'-' without names before it")
            tnode = items[i + 1]
            if isinstance(tnode, Lst):
                if tnode.head() != "either" or len(tnode) < 2:
                    raise ctx.err(tnode, "a type must be a name or (either type ...)")
                types = tuple(_sym(ctx, t, "a type name") for t in tnode.items[1:])
            else:
                types = (tnode.text,)
            if known_types is not None:
                for t in types:
                    if t not in known_types:
                        raise ctx.err(tnode, f"unknown type {t!r}")
            out.extend((p, types) for p in pending)
            pending = []
            i += 2
            continue
        name = _sym(ctx, it, "a name")
        if variables and not name.startswith("?"):
            raise ctx.err(it, f"expected a variable (?name), found {name!r}")
        if not variables and name.startswith("?"):
            raise ctx.err(it, f"expected a name, found the variable {name!r}")
        pending.append(it)
        i += 1
    out.extend((p, ("object",)) for p in pending)
    return out


def _check_requirements(ctx: _Ctx, node: Lst) -> frozenset:
    reqs = set()
    for r in node.items[1:]:
        name = _sym(ctx, r, "a requirement")
        if name in UNSUPPORTED_REQUIREMENTS:
            raise ctx.unsupported(r, f"requirement {name}")
        if name not in SUPPORTED_REQUIREMENTS:
            raise ctx.err(r, f"unknown requirement {name!r}")
        reqs.add(name)
    return frozenset(reqs)


def _check_define(ctx: _Ctx, top: Lst, kind: str) -> str:
    if top.head() != "define" or len(top) < 2:
        raise ctx.err(top, "a PDDL file must start with (define ...)")
    hdr = _lst(ctx, top.items[1], f"({kind} name)")
    if hdr.head() != kind or len(hdr) != 2:
        other = "problem" if kind == "domain" else "domain"
        if hdr.head() == other:
            raise ctx.err(hdr, f"expected a {kind} file, found a {other}")
        raise ctx.err(hdr, f"expected ({kind} name)")
    return _sym(ctx, hdr.items[1], f"the {kind} name")


# --------------------------------------------------------------------------------------------
# formulas


class _FormulaReader:
    """Reads preconditions, effects and goals against declared predicates and names."""

    def __init__(self, ctx: _Ctx, predicates: dict, objects: dict, variables: set[str],
                 requirements: frozenset, flags: dict):
        self.ctx, self.predicates, self.objects = ctx, predicates, objects
        self.variables, self.reqs, self.flags = variables, requirements, flags

    def term(self, node: Node) -> str:
        name = _sym(self.ctx, node, "a variable or object name")
        if name.startswith("?"):
            if name not in self.variables:
                raise self.ctx.err(node, f"undeclared variable {name!r}")
        elif name not in self.objects:
            raise self.ctx.err(node, f"undeclared object or constant {name!r}")
        return name

    def atom(self, node: Lst) -> Atom:
        if type(node) is FlatLst and node.words:          # no variables: plain names
            pred, *args = node.words
            if (self.predicates.get(pred) == len(args)
                    and all(a in self.objects for a in args)):
                return Atom(pred, tuple(args))
        if len(node) == 0:
            raise self.ctx.err(node, "expected an atom, found ()")
        pred = _sym(self.ctx, node.items[0], "a predicate name")
        args = tuple(self.term(a) for a in node.items[1:])
        if pred == "=":
            if len(args) != 2:
                raise self.ctx.err(node, "equality takes exactly two arguments")
            if ":equality" not in self.reqs and not self.flags.get("warned_eq"):
                self.flags["warned_eq"] = True
                self.ctx.warn(node, "uses '=' but :requirements lacks :equality")
            return Atom("=", args)
        if pred not in self.predicates:
            raise self.ctx.err(node, f"unknown predicate {pred!r}")
        if len(args) != self.predicates[pred]:
            raise self.ctx.err(node, f"wrong arity for {pred!r}: expected "
                                     f"{self.predicates[pred]} arguments, found {len(args)}")
        return Atom(pred, args)

    def _conj(self, node: Node, what: str) -> list[Lst]:
        """The literals of a conjunction, nested ``and``s flattened in order (an explicit
        stack: no depth of nesting reaches Python's recursion limit)."""
        out: list[Lst] = []
        stack = [node]
        while stack:
            node = _lst(self.ctx, stack.pop(), what)
            if len(node) == 0:
                continue
            head = node.head()
            if head == "and":
                stack.extend(reversed(node.items[1:]))
                continue
            if head in UNSUPPORTED_FORMULAS and head not in self.predicates:
                raise self.ctx.unsupported(node, UNSUPPORTED_FORMULAS[head])
            if head is None:
                raise self.ctx.err(node, f"expected a literal in {what}, found a nested list")
            out.append(node)
        return out

    def condition(self, node: Node, what: str) -> tuple[Literal, ...]:
        lits = []
        for lit in self._conj(node, what):
            if lit.head() == "not":
                if len(lit) != 2:
                    raise self.ctx.err(lit, "(not ...) takes exactly one formula")
                inner = _lst(self.ctx, lit.items[1], "an atom")
                ih = inner.head()
                if (ih in UNSUPPORTED_FORMULAS and ih not in self.predicates) or \
                        ih in ("and", "not"):
                    raise self.ctx.unsupported(
                        inner, "disjunctive preconditions (negation of a compound formula)")
                atom = self.atom(inner)
                if atom.pred != "=" and ":negative-preconditions" not in self.reqs \
                        and not self.flags.get("warned_neg"):
                    self.flags["warned_neg"] = True
                    self.ctx.warn(lit, "negative condition but :requirements lacks "
                                       ":negative-preconditions")
                lits.append(Literal(atom, True))
            else:
                lits.append(Literal(self.atom(lit), False))
        return tuple(lits)

    def effect(self, node: Node) -> tuple[tuple[Atom, ...], tuple[Atom, ...]]:
        add, delete = [], []
        for lit in self._conj(node, "an effect"):
            if lit.head() == "not":
                if len(lit) != 2:
                    raise self.ctx.err(lit, "(not ...) takes exactly one atom")
                inner = _lst(self.ctx, lit.items[1], "an atom")
                if inner.head() in UNSUPPORTED_FORMULAS and inner.head() not in self.predicates:
                    raise self.ctx.unsupported(inner, UNSUPPORTED_FORMULAS[inner.head()])
                a = self.atom(inner)
                if a.pred == "=":
                    raise self.ctx.err(inner, "equality cannot be an effect")
                delete.append(a)
            else:
                a = self.atom(lit)
                if a.pred == "=":
                    raise self.ctx.err(lit, "equality cannot be an effect")
                add.append(a)
        return tuple(dict.fromkeys(add)), tuple(dict.fromkeys(delete))


# --------------------------------------------------------------------------------------------
# domain


def _types_section(ctx: _Ctx, node: Lst, parents: dict[str, set[str]]) -> None:
    for sym, types in _typed_list(ctx, node.items[1:], None, variables=False):
        if sym.text == "object" and types == ("object",):
            continue
        parents.setdefault(sym.text, set()).update(types)
        for t in types:
            parents.setdefault(t, set())


def _close_types(ctx: _Ctx, parents: dict[str, set[str]], node: Node) -> dict:
    """Transitive closure of the supertype relation; reject cycles. Depth-first with an
    explicit stack, so a chain of any length is fine (FD accepts 1,200 levels)."""
    closed: dict[str, frozenset] = {"object": frozenset({"object"})}
    for root in list(parents):
        if root in closed:
            continue
        on_path: set[str] = {root}
        stack = [(root, iter(sorted(parents.get(root, ()))))]
        while stack:
            t, todo = stack[-1]
            p = next(todo, None)
            if p is None:
                acc = {t, "object"}
                for q in parents.get(t, ()):
                    acc |= closed[q]
                closed[t] = frozenset(acc)
                on_path.discard(t)
                stack.pop()
            elif p in on_path:
                raise ctx.err(node, f"the type hierarchy has a cycle through {p!r}")
            elif p not in closed:
                on_path.add(p)
                stack.append((p, iter(sorted(parents.get(p, ())))))
    return closed


def parse_domain(source: str | Path) -> Domain:
    text, path = _read(source)
    ctx = _Ctx(path)
    top = parse_sexpr(text, path)
    name = _check_define(ctx, top, "domain")
    requirements: frozenset = frozenset({":strips"})
    parents: dict[str, set[str]] = {"object": set()}
    constants_raw: list[tuple[Sym, tuple[str, ...]]] = []
    predicates: dict[str, int] = {}
    action_nodes: list[Lst] = []
    seen_sections: dict[str, Lst] = {}
    types_node: Node = top
    for sec in top.items[2:]:
        sec = _lst(ctx, sec, "a domain section")
        key = sec.head()
        if key in UNSUPPORTED_SECTIONS:
            raise ctx.unsupported(sec, UNSUPPORTED_SECTIONS[key])
        if key in (":requirements", ":types", ":constants", ":predicates"):
            if key in seen_sections:
                raise ctx.err(sec, f"duplicate {key} section")
            seen_sections[key] = sec
        if key == ":requirements":
            requirements = _check_requirements(ctx, sec)
        elif key == ":types":
            types_node = sec
            _types_section(ctx, sec, parents)
        elif key == ":constants":
            constants_raw = _typed_list(ctx, sec.items[1:], None, variables=False)
        elif key == ":predicates":
            for p in sec.items[1:]:
                p = _lst(ctx, p, "a predicate declaration")
                pname = _sym(ctx, p.items[0], "a predicate name") if len(p) else None
                if pname is None:
                    raise ctx.err(p, "empty predicate declaration")
                if pname in predicates or pname == "=":
                    raise ctx.err(p, f"duplicate predicate {pname!r}")
                args = _typed_list(ctx, p.items[1:], None, variables=True)
                predicates[pname] = len(args)
                for _, ts in args:
                    for t in ts:
                        if t not in parents:
                            raise ctx.err(p, f"unknown type {t!r} in predicate {pname!r}")
        elif key == ":action":
            action_nodes.append(sec)
        else:
            raise ctx.err(sec, f"unknown domain section {key!r}")
    if ":typing" not in requirements and len(parents) > 1:
        ctx.warn(types_node, "declares :types but :requirements lacks :typing")
    supertypes = _close_types(ctx, parents, types_node)
    constants: dict[str, frozenset] = {}
    for sym, ts in constants_raw:
        for t in ts:
            if t not in supertypes:
                raise ctx.err(sym, f"unknown type {t!r} for constant {sym.text!r}")
        if sym.text in constants:
            raise ctx.err(sym, f"duplicate constant {sym.text!r}")
        constants[sym.text] = frozenset().union(*(supertypes[t] for t in ts))
    flags: dict = {}
    actions: list[Action] = []
    seen: set[str] = set()
    for node in action_nodes:
        act = _parse_action(ctx, node, supertypes, constants, predicates, requirements, flags)
        if act.name in seen:
            raise ctx.err(node, f"duplicate action {act.name!r}")
        seen.add(act.name)
        actions.append(act)
    return Domain(name, requirements, supertypes, constants, predicates, tuple(actions), path)


def _parse_action(ctx: _Ctx, node: Lst, supertypes: dict, constants: dict, predicates: dict,
                  requirements: frozenset, flags: dict) -> Action:
    if len(node) < 2:
        raise ctx.err(node, "an action needs a name")
    name = _sym(ctx, node.items[1], "the action name")
    fields: dict[str, Node] = {}
    items = node.items[2:]
    if len(items) % 2:
        raise ctx.err(node, f"action {name!r}: every keyword needs a value")
    for k, v in zip(items[0::2], items[1::2], strict=True):
        key = _sym(ctx, k, "an action keyword")
        if key not in (":parameters", ":precondition", ":effect"):
            raise ctx.err(k, f"action {name!r}: unknown keyword {key!r}")
        if key in fields:
            raise ctx.err(k, f"action {name!r}: duplicate {key}")
        fields[key] = v
    params: list[str] = []
    ptypes: list[frozenset] = []
    if ":parameters" in fields:
        plist = _lst(ctx, fields[":parameters"], "the parameter list")
        for sym, ts in _typed_list(ctx, plist.items, supertypes, variables=True):
            if sym.text in params:
                raise ctx.err(sym, f"action {name!r}: duplicate parameter {sym.text!r}")
            params.append(sym.text)
            ptypes.append(frozenset(ts))
    reader = _FormulaReader(ctx, predicates, constants, set(params), requirements, flags)
    pre = reader.condition(fields[":precondition"], "a precondition") \
        if ":precondition" in fields else ()
    if ":effect" not in fields:
        raise ctx.err(node, f"action {name!r} has no :effect")
    add, delete = reader.effect(fields[":effect"])
    return Action(name, tuple(params), tuple(ptypes), pre, add, delete, node.line)


# --------------------------------------------------------------------------------------------
# problem


def parse_problem(source: str | Path, domain: Domain) -> Problem:
    text, path = _read(source)
    ctx = _Ctx(path)
    top = parse_sexpr(text, path)
    name = _check_define(ctx, top, "problem")
    domain_name: str | None = None
    objects: dict[str, frozenset] = dict(domain.constants)
    order: list[str] = list(domain.constants)
    init_node: Lst | None = None
    goal_node: Node | None = None
    requirements = domain.requirements
    for sec in top.items[2:]:
        sec = _lst(ctx, sec, "a problem section")
        key = sec.head()
        if key in UNSUPPORTED_SECTIONS:
            raise ctx.unsupported(sec, UNSUPPORTED_SECTIONS[key])
        if key == ":domain":
            if len(sec) != 2:
                raise ctx.err(sec, "expected (:domain name)")
            domain_name = _sym(ctx, sec.items[1], "the domain name")
            if domain_name != domain.name:
                raise ctx.err(sec.items[1], f"this problem is for domain {domain_name!r}, "
                                            f"but the domain file defines {domain.name!r}")
        elif key == ":requirements":
            requirements = requirements | _check_requirements(ctx, sec)
        elif key == ":objects":
            for sym, ts in _typed_list(ctx, sec.items[1:], domain.supertypes, variables=False):
                if sym.text in objects:
                    what = "a domain constant" if sym.text in domain.constants else "an object"
                    raise ctx.err(sym, f"duplicate object {sym.text!r} (already {what})")
                objects[sym.text] = frozenset().union(*(domain.supertypes[t] for t in ts))
                order.append(sym.text)
        elif key == ":init":
            if init_node is not None:
                raise ctx.err(sec, "a second :init section (the problem has one already)")
            init_node = sec
        elif key == ":goal":
            if goal_node is not None:
                raise ctx.err(sec, "a second :goal section (the problem has one already)")
            if len(sec) != 2:
                raise ctx.err(sec, "expected (:goal formula)")
            goal_node = sec.items[1]
        else:
            raise ctx.err(sec, f"unknown problem section {key!r}")
    if domain_name is None:
        raise ctx.err(top, "the problem has no (:domain name)")
    if goal_node is None:
        raise ctx.err(top, "the problem has no :goal")
    reader = _FormulaReader(ctx, domain.predicates, objects, set(), requirements, {})
    init: set[Atom] = set()
    if init_node is not None:
        for item in init_node.items[1:]:
            item = _lst(ctx, item, "an initial fact")
            head = item.head()
            if head == "=":
                raise ctx.unsupported(item, "numeric fluents (= in :init)")
            if head in UNSUPPORTED_FORMULAS or head == "and":
                raise ctx.unsupported(item, UNSUPPORTED_FORMULAS.get(head, "(and ...) in :init"))
            if head == "not":  # closed-world assumption: a negative initial fact says nothing
                if len(item) != 2:
                    raise ctx.err(item, "(not ...) takes exactly one atom")
                reader.atom(_lst(ctx, item.items[1], "an atom"))
                continue
            init.add(reader.atom(item))
    goal = reader.condition(goal_node, "the goal")
    return Problem(name, domain_name, objects, tuple(order), frozenset(init), goal, path)


def load(domain: str | Path, problem: str | Path) -> tuple[Domain, Problem]:
    """Parse both files (paths or PDDL text)."""
    d = parse_domain(domain)
    return d, parse_problem(problem, d)
