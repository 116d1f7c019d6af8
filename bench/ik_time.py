"""The Panda's IK alone, as the arm's feasibility pass calls it (16 restarts).

    python3 bench/ik_time.py [--poses 600] [--far 150]

Reachable poses: the hand at random configurations within the joint limits (seed 0); out
of reach: the first ``--far`` of them with the position scaled by 1.6 from the base.
Printed: milliseconds a pose, the misses, and a checksum of the configurations found (equal
before and after a change that should not change answers).
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from utamp.arm.robot import RobotArm
from utamp.geometry import Pose


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--poses", type=int, default=600)
    ap.add_argument("--far", type=int, default=150)
    args = ap.parse_args()
    arm = RobotArm(np.zeros(3))
    rng = np.random.default_rng(0)
    arm.ik(arm.hand_pose(arm.rest))                     # kernels loaded, outside the clock
    near = [arm.hand_pose(rng.uniform(arm.lower, arm.upper)) for _ in range(args.poses)]
    far = [Pose(p.position * 1.6, p.rotation) for p in near[:args.far]]
    for name, poses in (("reachable", near), ("out of reach", far)):
        t0 = time.perf_counter()
        res = [arm.ik(p, restarts=16) for p in poses]
        ms = 1e3 * (time.perf_counter() - t0) / len(poses)
        print(f"{name}: {ms:.3f} ms a pose, {sum(not r.reached for r in res)} of "
              f"{len(poses)} missed, checksum {float(sum(np.sum(r.q) for r in res)):.9f}")


if __name__ == "__main__":
    main()
