"""Classic planning domains written for utamp, with seeded problem generators.

Used by the tests (every plan validated) and by ``bench/`` (growing sizes against Fast
Downward and pyperplan). Each generator returns PDDL problem text.
"""

from __future__ import annotations

import random
from importlib import resources


def domain_text(name: str) -> str:
    """PDDL text of one shipped domain: blocksworld, gripper, logistics, visitall."""
    return resources.files("utamp.examples").joinpath("domains", f"{name}.pddl").read_text()


def _problem(name: str, domain: str, objects: str, init: list[str], goal: list[str]) -> str:
    return (f"(define (problem {name}) (:domain {domain})\n  (:objects {objects})\n"
            f"  (:init {' '.join(init)})\n  (:goal (and {' '.join(goal)})))\n")


def _towers(blocks: list[str], rng: random.Random) -> list[list[str]]:
    order = blocks[:]
    rng.shuffle(order)
    towers: list[list[str]] = []
    for b in order:
        if towers and rng.random() < 0.6:
            rng.choice(towers).append(b)
        else:
            towers.append([b])
    return towers


def _tower_facts(towers: list[list[str]]) -> list[str]:
    facts = []
    for t in towers:
        facts.append(f"(ontable {t[0]})")
        facts.extend(f"(on {a} {b})" for b, a in zip(t, t[1:], strict=False))
        facts.append(f"(clear {t[-1]})")
    return facts


def blocksworld(n: int, seed: int = 0) -> str:
    rng = random.Random(seed)
    blocks = [f"b{i}" for i in range(1, n + 1)]
    init = [*_tower_facts(_towers(blocks, rng)), "(handempty)"]
    goal = [f for f in _tower_facts(_towers(blocks, rng)) if f.startswith("(on ")]
    if not goal:
        goal = [f"(on {blocks[0]} {blocks[-1]})"] if n > 1 else [f"(ontable {blocks[0]})"]
    return _problem(f"bw-{n}-{seed}", "blocksworld", " ".join(blocks), init, goal)


def gripper(n_balls: int, seed: int = 0) -> str:
    balls = [f"ball{i}" for i in range(1, n_balls + 1)]
    objs = f"rooma roomb - room left right - gripper {' '.join(balls)} - ball"
    init = ["(at-robby rooma)", "(free left)", "(free right)",
            *(f"(at {b} rooma)" for b in balls)]
    goal = [f"(at {b} roomb)" for b in balls]
    return _problem(f"gripper-{n_balls}", "gripper", objs, init, goal)


def logistics(cities: int, locs: int, packages: int, planes: int = 1, seed: int = 0) -> str:
    rng = random.Random(seed)
    init, objs = [], {"city": [], "location": [], "airport": [], "truck": [],
                      "airplane": [], "package": []}
    places = []
    for c in range(1, cities + 1):
        objs["city"].append(f"c{c}")
        objs["airport"].append(f"c{c}-ap")
        init.append(f"(in-city c{c}-ap c{c})")
        places.append(f"c{c}-ap")
        for k in range(1, locs + 1):
            objs["location"].append(f"c{c}-l{k}")
            init.append(f"(in-city c{c}-l{k} c{c})")
            places.append(f"c{c}-l{k}")
        objs["truck"].append(f"t{c}")
        init.append(f"(at t{c} c{c}-l{rng.randint(1, locs)})" if locs else f"(at t{c} c{c}-ap)")
    for a in range(1, planes + 1):
        objs["airplane"].append(f"a{a}")
        init.append(f"(at a{a} {rng.choice(objs['airport'])})")
    goal = []
    for p in range(1, packages + 1):
        objs["package"].append(f"p{p}")
        init.append(f"(at p{p} {rng.choice(places)})")
        goal.append(f"(at p{p} {rng.choice(places)})")
    text = " ".join(f"{' '.join(v)} - {t}" for t, v in objs.items() if v)
    return _problem(f"logistics-{cities}-{locs}-{packages}-{seed}", "logistics", text,
                    init, goal)


def visitall(width: int, height: int, robots: int = 1, walls: float = 0.0,
             seed: int = 0) -> str:
    """A grid with random walls (kept connected enough to be mostly solvable)."""
    rng = random.Random(seed)
    cells = [(x, y) for x in range(width) for y in range(height)]
    name = {c: f"c{c[0]}-{c[1]}" for c in cells}
    wall = {c for c in cells[1:] if rng.random() < walls}
    free = [c for c in cells if c not in wall]
    starts = free[:robots]
    init = []
    for (x, y) in cells:
        for dx, dy in ((1, 0), (-1, 0), (0, 1), (0, -1)):
            nb = (x + dx, y + dy)
            if nb in name:
                init.append(f"(adjacent {name[(x, y)]} {name[nb]})")
    init += [f"(wall {name[c]})" for c in sorted(wall)]
    for i, c in enumerate(starts):
        init += [f"(at r{i} {name[c]})", f"(occupied {name[c]})", f"(visited {name[c]})"]
    goal = [f"(visited {name[c]})" for c in free]
    objs = f"{' '.join(name[c] for c in cells)} - cell {' '.join(f'r{i}' for i in range(robots))}"
    return _problem(f"visitall-{width}x{height}-{robots}-{seed}", "visitall",
                    objs + " - robot", init, goal)


GENERATORS = {
    "blocksworld": lambda size, seed=0: blocksworld(size, seed),
    "gripper": lambda size, seed=0: gripper(size, seed),
    "logistics": lambda size, seed=0: logistics(max(2, size // 3), 2, size, 1, seed),
    "visitall": lambda size, seed=0: visitall(size, size, 2, 0.1, seed),
}


def example(spec: str) -> tuple[str, str]:
    """``"blocksworld:12"`` -> (domain text, problem text); size and ``:seed`` optional."""
    parts = spec.split(":")
    name = parts[0]
    if name not in GENERATORS:
        raise KeyError(f"unknown example {name!r}; choose from {', '.join(sorted(GENERATORS))}")
    if len(parts) > 3:
        raise ValueError("expected NAME[:SIZE[:SEED]]")
    size = _number(parts[1], "size", 1, MAX_SIZE) if len(parts) > 1 else 8
    seed = _number(parts[2], "seed", 0, 2**31 - 1) if len(parts) > 2 else 0
    return domain_text(name), GENERATORS[name](size, seed)


MAX_SIZE = 10_000   # beyond this a generated problem is no longer an example


def _number(text: str, what: str, lo: int, hi: int) -> int:
    try:
        value = int(text)
    except ValueError:
        raise ValueError(f"{what} must be a whole number, got {text!r}") from None
    if not lo <= value <= hi:
        raise ValueError(f"{what} must be from {lo} to {hi:,}, got {value}")
    return value
