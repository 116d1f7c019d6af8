"""The simulator's solid boxes as static pybullet bodies beside the arm, and the query
that says which link enters which box.

The arm's own collision shapes are the URDF's (the Panda's convex link meshes). The
fingers are left out: utamp's hand model (utamp.sim.hand) already checks where the fingers
are, against the same boxes, to 1 mm; the Panda's finger meshes would touch the object
they close on. The base link is left out too: it is fixed to the table it stands on, and
pybullet reports no contact between two static bodies; so are the links fixed to it.

The arm is checked against itself too, each link against every other but its parent
(pybullet's self-collision), less the pairs that touch by construction (``_touching``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..geometry import Box
from .robot import RobotArm, _quat_xyzw


@dataclass(frozen=True)
class Contact:
    link: str
    other: str
    depth: float          # metres of penetration, positive


class Obstacles:
    """One static pybullet box per solid; objects follow the simulator's world."""

    def __init__(self, arm: RobotArm, solids: list[tuple[Box, str]], self_pairs: bool = True):
        """``self_pairs``: find the arm's own pairs that touch by construction (the first
        set of a world; a second set beside it, read only by :meth:`entered`, needs none)."""
        pb, c = arm.pb, arm.client
        self.arm = arm
        self.bodies: dict[str, int] = {}
        self.names: dict[int, str] = {}
        self.enabled: dict[str, bool] = {}
        for box, _kind in solids:
            shape = pb.createCollisionShape(pb.GEOM_BOX, halfExtents=(box.size / 2).tolist(),
                                            physicsClientId=c)
            body = pb.createMultiBody(0.0, shape, -1, box.pose.position.tolist(),
                                      _quat_xyzw(box.pose.rotation), physicsClientId=c)
            self.bodies[box.name] = body
            self.names[body] = box.name
            self.enabled[box.name] = True
        skip = {arm.links[n] for n in arm.model.finger_links if n in arm.links}
        # and the links fixed to the base before the first joint (the xArm's URDF roots
        # it at a "world" link, so its base link is a child of that, not the root)
        skip |= {j for j in arm.links.values() if j < arm.joints[0]}
        self.link_names = {j: n for n, j in arm.links.items()}
        self.link_names[-1] = arm.model.base_link
        self.checked = {j for j in self.link_names if j not in skip}
        self.touching = self._touching() if self_pairs else set()

    def _touching(self) -> set[tuple[int, int]]:
        """Pairs of the arm's own links left out of the self-collision check: those that
        touch at the ready pose with the fingers open (the hand and link 7, joined through
        the fixed flange; the two fingers), and every pair with a finger (they slide along
        the hand)."""
        pb, c, arm = self.arm.pb, self.arm.client, self.arm
        arm.set_q(arm.rest, 2 * arm.finger_travel)
        pb.performCollisionDetection(physicsClientId=c)
        out = {tuple(sorted((cp[3], cp[4]))) for cp in pb.getContactPoints(
            bodyA=arm.robot, bodyB=arm.robot, physicsClientId=c)}
        fingers = [arm.links[n] for n in arm.model.finger_links if n in arm.links]
        out |= {tuple(sorted((f, j))) for f in fingers for j in self.link_names if f != j}
        for a, b in out:                  # and pybullet spends no time on them
            pb.setCollisionFilterPair(arm.robot, arm.robot, a, b, 0, physicsClientId=c)
        return out

    def remove(self) -> None:
        """Take every box out of the arm's world (before the arm is reused)."""
        for body in self.bodies.values():
            self.arm.pb.removeBody(body, physicsClientId=self.arm.client)
        self.bodies.clear()
        self.names.clear()

    def move(self, name: str, position: np.ndarray, rotation: np.ndarray) -> None:
        self.arm.pb.resetBasePositionAndOrientation(
            self.bodies[name], np.asarray(position, float).tolist(), _quat_xyzw(rotation),
            physicsClientId=self.arm.client)

    def enable(self, name: str, on: bool) -> None:
        """A held object is no obstacle of the arm that holds it."""
        if self.enabled[name] != on:
            mask = -1 if on else 0
            self.arm.pb.setCollisionFilterGroupMask(self.bodies[name], -1, mask, mask,
                                                    physicsClientId=self.arm.client)
            self.enabled[name] = on

    def contacts(self) -> tuple:
        """pybullet's contact points of the arm at the configuration its copy is in: one
        query that :meth:`entered` and :meth:`deepest` of every body set in the same world
        can read (a pose checked against the static bodies and the boxes beside at once)."""
        pb, c = self.arm.pb, self.arm.client
        pb.performCollisionDetection(physicsClientId=c)
        return pb.getContactPoints(bodyA=self.arm.robot, physicsClientId=c)

    def entered(self, tolerance: float, contacts: tuple | None = None
                ) -> dict[str, Contact]:
        """Per box a checked link enters beyond ``tolerance``, the deepest such contact,
        at the configuration pybullet's copy of the arm is in (the arm into itself not
        counted); ``contacts``: :meth:`contacts` there, if queried already."""
        out: dict[str, Contact] = {}
        robot = self.arm.robot
        for cp in self.contacts() if contacts is None else contacts:
            link, depth = cp[3], -cp[8]
            if depth <= tolerance or cp[2] == robot or link not in self.checked:
                continue
            name = self.names.get(cp[2])
            if name is not None and (name not in out or depth > out[name].depth):
                out[name] = Contact(self.link_names[link], name, depth)
        return out

    def deepest(self, tolerance: float, contacts: tuple | None = None) -> Contact | None:
        """The deepest penetration beyond ``tolerance`` of a checked link into a box, at
        the configuration pybullet's copy of the arm is in; ``contacts``: as
        :meth:`entered`'s."""
        worst: Contact | None = None
        robot = self.arm.robot
        for cp in self.contacts() if contacts is None else contacts:
            link, depth = cp[3], -cp[8]
            if depth <= tolerance or (worst is not None and depth <= worst.depth):
                continue
            if cp[2] == robot:                          # the arm into itself
                pair = tuple(sorted((link, cp[4])))
                if pair not in self.touching:
                    worst = Contact(self.link_names[link], self.link_names[cp[4]], depth)
            elif link in self.checked and cp[2] in self.names:
                worst = Contact(self.link_names[link], self.names[cp[2]], depth)
        return worst
