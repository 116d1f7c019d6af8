"""Geometry benchmarks (pytest-benchmark): perception of a 50-object scene, static tables.

    python3 -m pytest bench/test_geometry_bench.py --benchmark-enable --benchmark-only
"""

from __future__ import annotations

import numpy as np

from utamp.geometry import Box, Pose, perceive, rotation_from_rpy, tabletop_parts
from utamp.geometry import tables as T

BASE = np.array([2.0, 0.0, 0.0])


def scene_50(seed: int = 0) -> list[Box]:
    """50 blocks on a 2 m x 2 m table: 30 standing alone, 10 stacks of two; any yaw."""
    rng = np.random.default_rng(seed)
    table = Box("table", np.array([2.0, 2.0, 0.1]), Pose(np.array([0, 0, -0.05]), np.eye(3)),
                "support")
    boxes = []
    cells = rng.permutation(64)[:40]
    for i, c in enumerate(cells):
        size = rng.uniform(0.04, 0.1, 3)
        x, y = -0.875 + 0.25 * (c % 8), -0.875 + 0.25 * (c // 8)
        R = rotation_from_rpy(0, 0, rng.uniform(-np.pi, np.pi))
        boxes.append(Box(f"b{i}", size, Pose(np.array([x, y, size[2] / 2]), R)))
        if i < 10:
            top = rng.uniform(0.04, 0.1, 3)
            boxes.append(Box(f"c{i}", top, Pose(np.array([x, y, size[2] + top[2] / 2]), R)))
    parts = tabletop_parts(table, boxes, free_room=False)
    return boxes + parts


def test_perceive_50_objects(benchmark):
    boxes = scene_50()
    objects = [b for b in boxes if b.kind == "object"]
    assert len(objects) == 50
    percept = benchmark(perceive, boxes, BASE)
    assert len(percept.facts) > 6 * 50


def _tables():
    for f in (T.isopposite, T.base2base, T.free_parts_of_grasp):
        f.cache_clear()
    return len(T.base2base()), len(T.isopposite()), len(T.free_parts_of_grasp())


def test_static_tables(benchmark):
    assert benchmark(_tables) == (222, 6, 24)
