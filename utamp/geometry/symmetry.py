"""Grasps and placements up to a box's symmetry: the smaller task a scene is planned as
when it leaves both at their defaults (all 24 grasps, all 37 placements).

The abstraction sees a box only through its six labelled parts, and its static tables
(the legal grasps and placements, opposite sides, ``base2base``, the Kin tests) do not
change when a box's labels are turned by any of the cube's 24 rotations. Two reductions
follow, each keeping a plan for every task that has one (docs/scenes.md, "Grasps and
placements up to symmetry"):

1. **Mirror grasps.** (palm, f1, f2) and (palm, f2, f1) touch the same three parts, so a
   Pick with either leaves the same state: one of each pair is kept. Not under the arm
   test, which asks each finger order of the arm (the arm's wrist limits tell them apart).
2. **Upright placements.** A box put down on side f ends, up to relabelling its parts, in
   the state of one put down on ``under``; and whenever some grasp can take a box standing
   upright and put it down on some side, some grasp can take it and put it down on
   ``under`` (checked exhaustively over every side nearest the robot and every support
   orientation, for the paper's and the base-or-top Kin tests: tests/test_symmetry.py).
   So Place puts boxes down on ``under`` only. Goals keep their meaning: ``A on B`` asks
   for A's ``under`` on B's ``on``, which only an upright A on an upright B gives. The
   lemma needs every box upright when picked: it holds in support mode for a scene whose
   boxes all stand upright and none is in the hand. A box taken from a space may have only
   grasps whose palm would face away from the robot once put down upright (the tests show
   such cases), so hybrid scenes keep every placement; container scenes have no Place.
3. **Top grasps.** With placements upright, a box put down is in the same state whatever
   grasp it was held with (its sides face air again, its base follows from the support's),
   so grasps differ only in whether they can be made. A top grasp (palm on ``on``, the
   fingers on either horizontal pair) can be made wherever any grasp of a box standing
   upright can: its top must be clear for any pick, and any other grasp that avoids the
   contact face holds the box by a horizontal pair, which a top grasp can take too; and
   the palm on top is never opposite a horizontal base side (the paper's Kin) and is the
   top (base-or-top). So the two top grasps are kept, when every box's side nearest the
   robot is horizontal and every box is at least as tall as the hand's fingers are long
   (``grasps.FINGER_LENGTH``: from the top, the fingertips of a shorter box's grasp meet
   the table, which the abstraction does not see). Not under the arm test, whose answers
   differ grasp by grasp.
"""

from __future__ import annotations

from .grasps import Grasp, legal_grasps
from .parts import SIDES
from .placements import Placement, legal_placements

UPRIGHT = "under"          # the side a box is put down on in the reduced task
TOP_GRASPS: tuple[Grasp, ...] = (("on", "left", "right"), ("on", "front", "back"))
HORIZONTAL = tuple(p for p in SIDES if p not in ("on", UPRIGHT))   # across "up"


def one_per_mirror(grasps) -> list[Grasp]:
    """``grasps`` without the second of each mirror pair (palm, f2, f1), in their order."""
    out: list[Grasp] = []
    for g in grasps:
        if (g[0], g[2], g[1]) not in out:
            out.append(g)
    return out


def is_full(grasps, placements) -> bool:
    """Are ``grasps`` and ``placements`` every legal one (the defaults), the only lists
    closed under turning a box's labels?"""
    return set(grasps) == set(legal_grasps()) and set(placements) == set(legal_placements())


def upright_placements(placements) -> list[Placement]:
    """The placements that put a box down on ``under``, and ``in``/``in`` (Pick and Place
    share the list: a box standing upright is picked under an ``under`` placement too)."""
    return [p for p in placements if p[0] in (UPRIGHT, "in")]


__all__ = ["HORIZONTAL", "TOP_GRASPS", "UPRIGHT", "is_full", "one_per_mirror",
           "upright_placements"]
