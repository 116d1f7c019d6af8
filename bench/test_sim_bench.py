"""Simulator benchmarks (pytest-benchmark): checking the green-blocks plan, and planning it
in the same run for the ratio.

    python3 -m pytest bench/test_sim_bench.py --benchmark-enable --benchmark-only
"""

from __future__ import annotations

import pytest

from utamp.execution import solve_scene
from utamp.run import execute
from utamp.scene import load_scene, scene_path


@pytest.fixture(scope="module")
def green():
    scene = load_scene(scene_path("green-blocks"))
    sol = solve_scene(scene)
    execute(scene, sol)          # first call apart: imports, first allocations
    return scene, sol


def test_check_green_blocks(benchmark, green):
    scene, sol = green
    report = benchmark(execute, scene, sol)
    assert report.ok
    benchmark.extra_info["samples"] = report.samples
    if benchmark.stats is not None:        # None in the test suite (--benchmark-disable)
        benchmark.extra_info["samples_per_s"] = report.samples / benchmark.stats.stats.median


def test_plan_green_blocks(benchmark, green):
    scene, _ = green
    sol = benchmark(solve_scene, scene)
    assert sol.solved
