"""What the arm's feasibility pass costs on a table of N cubes, every grasp and placement
allowed (the ``[task]`` defaults), each layout new to the process.

    python3 bench/arm_pass.py [--cubes 10] [--layouts 4] [--seed 0]

Cubes of 4-6 cm at random 11 cm apart, 30-65 cm ahead of a Panda at the origin, within
+-35 cm across (no [robot] section: the default arm); a goal of one cube on another. The
process' cache of the arm's answers is emptied before each layout, after one untimed layout
has loaded the kernels and the URDF (the pybullet arm comes from the process' pool, as a
new scene in a process finds it). Printed: the pass's seconds, the poses asked, those
computed (distinct: one IK each), and the facts kept.
"""

from __future__ import annotations

import argparse
import random
import statistics
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))

from tests.scene_gen import spread  # noqa: E402
from utamp.arm.reach import forget_answers  # noqa: E402
from utamp.execution.problem import utamp_task  # noqa: E402
from utamp.scene import load_scene  # noqa: E402


def table(seed: int, n: int) -> str:
    rng = random.Random(seed)
    pos = spread(rng, n, (0.3, 0.65), (-0.35, 0.35), 0.11)
    size = [round(rng.uniform(0.04, 0.06), 4) for _ in range(n)]
    big = max(range(n), key=lambda i: size[i])
    small = min(range(n), key=lambda i: size[i])
    out = ['[scene]\nname = "cubes"\nrobot_base = [0.0, 0.0, 0.0]\n[task]\nmode = "support"\n'
           f'goal = ["c{small} on c{big}", "hand empty"]\n[[table]]\nname = "table"\n'
           'size = [0.8, 1.0, 0.05]\nposition = [0.45, 0.0, -0.025]\n']
    for i, ((x, y), s) in enumerate(zip(pos, size, strict=True)):
        out.append(f'[[object]]\nname = "c{i}"\nsize = [{s}, {s}, {s}]\n'
                   f'position = [{x:.4f}, {y:.4f}, {s / 2}]\n')
    return "\n".join(out)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--cubes", type=int, default=10)
    ap.add_argument("--layouts", type=int, default=4)
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args()
    utamp_task(load_scene(table(10_000, args.cubes)))        # kernels loaded, untimed
    seconds = []
    for k in range(args.layouts):
        forget_answers()
        t = utamp_task(load_scene(table(args.seed + k, args.cubes)))
        a = t.arm
        seconds.append(a.seconds)
        print(f"layout {args.seed + k}: {args.cubes} cubes, the pass {a.seconds:.2f} s, "
              f"{a.asked} poses asked, {a.computed} computed, {len(a.facts)} facts")
    print(f"median {statistics.median(seconds):.2f} s, max {max(seconds):.2f} s")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
