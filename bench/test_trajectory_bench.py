"""Trajectory benchmarks (pytest-benchmark): a plan's motions at once against one by one.

    python3 -m pytest bench/test_trajectory_bench.py --benchmark-enable --benchmark-only

The motions are those of the plans utamp finds for green-blocks (34) and hanoi:8 (510).
"""

from __future__ import annotations

import functools

import pytest

from utamp.execution import solve_scene, spline_trajectory
from utamp.execution.trajectory import spline_trajectories
from utamp.scene import open_scene


@functools.cache
def motions(name: str) -> list:
    res = solve_scene(open_scene(name))
    assert res.solved
    return [list(a.via) for a in res.actions if a.kind in ("moveF", "moveH")]


@pytest.mark.parametrize("name", ["green-blocks", "hanoi:8"])
def test_motions_at_once(benchmark, name):
    got = benchmark(spline_trajectories, motions(name), 50)
    assert len(got) == len(motions(name))


@pytest.mark.parametrize("name", ["green-blocks", "hanoi:8"])
def test_motions_one_by_one(benchmark, name):
    got = benchmark(lambda: [spline_trajectory(m, 50) for m in motions(name)])
    assert len(got) == len(motions(name))
