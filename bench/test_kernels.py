"""Kernel micro-benchmarks (pytest-benchmark), run once each as tests in the suite; timed by
``python3 -m pytest bench/ --benchmark-enable --benchmark-only``.

Timings are never asserted; they make regressions visible.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from utamp.examples import classic
from utamp.search import heuristic as H
from utamp.search.ground import ground
from utamp.search.lazy_search import lazy_gbfs, warm_up
from utamp.search.pddl import load

REF = Path(__file__).resolve().parent.parent / "tests" / "data" / "reference"


def _task(domain_text: str, problem_text: str):
    d, p = load(domain_text, problem_text)
    return ground(d, p)


@pytest.fixture(scope="module")
def logistics():
    return _task(classic.domain_text("logistics"), classic.logistics(5, 3, 20, 2, 3))


@pytest.mark.parametrize("kind", ["ff", "add"])
def test_heuristic_evaluation(benchmark, logistics, kind):
    """One h evaluation of the initial state (evaluations/s = 1 / mean)."""
    T = H.make_kernel_task(logistics)
    S, heap = H.make_scratch(logistics)
    state = H.pack_state(logistics.init, logistics.n_facts)
    H.evaluate(state, H.HEURISTICS[kind], True, T, S, heap)
    h = benchmark(H.evaluate, state, H.HEURISTICS[kind], True, T, S, heap)
    assert h[0] > 0


def test_search_gripper(benchmark):
    task = _task(classic.domain_text("gripper"), classic.gripper(30))
    warm_up()
    res = benchmark(lazy_gbfs, task)
    assert res.status == "solved"


def test_ground_utamp_hybrid(benchmark):
    d, p = load(REF / "reference-domain.pddl", REF / "hybrid_dinner_mini.pddl")
    task = benchmark(ground, d, p)
    assert task.n_ops > 0


def test_parse_utamp_domain(benchmark):
    text = (REF / "reference-domain.pddl").read_text()
    from utamp.search.pddl import parse_domain
    dom = benchmark(parse_domain, text)
    assert dom.actions


@pytest.mark.parametrize("name", ["green-blocks", "kitchen:12"])
def test_scene_evaluation(benchmark, name):
    """h_FF of a scene's initial state as its search sees it (STRIPS): green-blocks' 352
    operators, kitchen:12's 17,988 (139,440 preconditions)."""
    from utamp.execution.problem import utamp_task
    from utamp.scene import open_scene
    from utamp.search.solve import ground_task
    t = utamp_task(open_scene(name))
    g = ground_task(*load(t.domain, t.problem), "strips")
    T, (S, heap) = H.make_kernel_task(g), H.make_scratch(g)
    state = H.pack_state(g.init, g.n_facts)
    h, _ = benchmark(H.evaluate, state, H.H_FF, True, T, S, heap)
    assert h > 0
