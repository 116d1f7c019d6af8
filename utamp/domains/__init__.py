"""utamp.domains: the U-TAMP PDDL domains (package data) and the static tables they need.

``domain_text(mode)`` gives the compact domain for a task mode: "support" (Pick, Place),
"container" (Pick-space, Place-space) or "hybrid" (all four, with clean and cook). The
static facts a problem carries are computed from geometry, above this package
(:func:`utamp.execution.problem.static_facts`).
"""

from __future__ import annotations

import re
from importlib import resources

from . import vocabulary as V

MODES = {"support": ("pick", "place"), "container": ("pick-space", "place-space"),
         "hybrid": ("pick", "place", "pick-space", "place-space", "clean", "cook")}
_BLOCK = re.compile(r"^  ;; === (\S+)\n(.*?)^  ;; === end\n", re.S | re.M)


# each pick's and place's legal-grasp line, before which a denial precondition goes
_GRASP_LINE = re.compile("^( +)" + re.escape(str(V.isgrasp("?o1-h-p", "?o1-h-f1", "?o1-h-f2"))),
                         re.M)


# the paper's Kin test in each action: the palm not opposite the base side of o1 (pick,
# place) or of the space o2 (pick-space, place-space)
_KIN = re.compile(re.escape(f"(not {V.isopposite('?o@-base', '?o1-h-p')})").replace("@",
                                                                                    "([12])"))


def domain_text(mode: str = "hybrid", denials: bool = False, kin: str = "paper",
                settle: bool = False) -> str:
    """The compact U-TAMP domain with the actions of ``mode``; with ``denials``, each
    pick and place also asks that the arm was not found unable to do it
    (``vocabulary.denied``; only then, so the domain is otherwise the paper's). ``kin``:
    "paper" (the palm not opposite the base side) or "base-or-top" (the palm on the base
    side or on top: a static table, ``vocabulary.kin_palm``; docs/kinematics.md) or "arm"
    (what the scene's arm can do, computed before planning: ``vocabulary.arm_pick`` and
    ``arm_place`` facts, utamp.execution.reach; docs/arm.md)."""
    if mode not in MODES:
        raise ValueError(f"unknown mode {mode!r}; choose from {', '.join(MODES)}")
    if kin not in V.KIN_TESTS:
        raise ValueError(f"unknown kin test {kin!r}; choose from {', '.join(V.KIN_TESTS)}")
    text = resources.files("utamp.domains").joinpath("utamp.pddl").read_text()
    keep = MODES[mode] + (("settle",) if settle and "pick" in MODES[mode] else ())

    def block(m: re.Match) -> str:
        if m.group(1) not in keep:
            return ""
        if kin != "arm" or m.group(1) not in V.ARM_TESTS:
            return m.group(2)
        body, n = _KIN.subn(V.ARM_TESTS[m.group(1)], m.group(2))
        assert n == 1, (m.group(1), n)
        return body

    text = _BLOCK.sub(block, text)
    if kin == "arm":
        text = text.replace("(:predicates\n", "(:predicates\n    " +
                            "\n    ".join(V.ARM_DECLARATIONS) + "\n", 1)
    if kin == "base-or-top":
        # the top: ?o1-force in pick and place (the side opposite the one it rests on);
        # the top of a space's upright contents in pick-space and place-space
        text, n = _KIN.subn(lambda m: str(V.kin_palm(f"?o{m.group(1)}-base",
                                                     "?o1-force" if m.group(1) == "1"
                                                     else V.ON, "?o1-h-p")), text)
        assert n == sum(a in keep for a in V.ARM_TESTS), n    # the four with a Kin line
        text = text.replace("(:predicates\n", f"(:predicates\n    {V.KIN_DECLARATION}\n", 1)
    if not settle:                            # the domain exactly as before such goals
        text = "".join(line for line in text.splitlines(keepends=True)
                       if not line.strip().startswith(V.SETTLE_DECLARATIONS))
    if "settle" in keep:                      # left on a table for good: never picked
        text, n = re.subn(r"(\(:action pick\n.*?:precondition \(and\n)( +)",
                          lambda m: f"{m.group(1)}{m.group(2)}{V.NOT_SETTLED}\n{m.group(2)}",
                          text, count=1, flags=re.S)
        assert n == 1
    if denials:
        text = text.replace("(:predicates\n", f"(:predicates\n    {V.DENIED_DECLARATION}\n", 1)
        text, n = _GRASP_LINE.subn(lambda m: f"{m.group(1)}{V.DENIED_PRECONDITION}\n"
                                   f"{m.group(0)}", text)
        assert n == sum(a in keep for a in ("pick", "place", "pick-space", "place-space"))
    return text


_PICK = re.compile(r"(\(:action pick(?:-space)?\n.*?:precondition \(and\n)( +)", re.S)


def fix_picks(text: str) -> str:
    """The domain ``text`` with each pick and pick-space asking that the object is not
    ``(stays o)``: left where it stands in a round of objects (utamp.execution.rounds).
    Only a precondition more, so each plan of it is a plan of ``text``."""
    if V.STAYS_DECLARATION in text:
        return text
    out = text.replace("(:predicates\n", f"(:predicates\n    {V.STAYS_DECLARATION}\n", 1)
    out, n = _PICK.subn(lambda m: f"{m.group(1)}{m.group(2)}{V.NOT_STAYS}\n{m.group(2)}", out)
    assert n >= 1, "a domain without pick"
    return out
