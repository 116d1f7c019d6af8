"""The top-down pictures read: labels never overlap, the legend names only what is drawn,
one base with a rail, the failure marked (utamp.sim.render)."""

from __future__ import annotations

import itertools

import pytest

pytest.importorskip("matplotlib", reason="UNTESTED: pictures (pip install -e '.[dev]')")

from utamp.execution import solve_scene  # noqa: E402
from utamp.run import execute  # noqa: E402
from utamp.scene import load_scene, open_scene  # noqa: E402
from utamp.sim import render  # noqa: E402

from .scene_gen import FAR_PANDA  # noqa: E402


@pytest.fixture
def capture(monkeypatch):
    """The figure draw_png makes, kept open instead of closed."""
    figs = []
    plt = render._plt()
    close = plt.close
    monkeypatch.setattr(plt, "close", lambda fig=None: figs.append(fig))
    yield figs
    for f in figs:
        close(f)


def _png(scene, tmp_path, capture, **kw):
    sol = solve_scene(scene)
    report = execute(scene, sol, **kw)
    render.draw_png(scene, report, str(tmp_path / "p.png"))
    return capture[-1], report


def _label_boxes(ax):
    r = ax.figure.canvas.get_renderer()
    return [(t.get_text(), t.get_window_extent(r)) for t in ax.texts if t.get_visible()
            and t.get_text() not in ("10 cm",)]


@pytest.mark.parametrize("name", ["green-blocks", "hanoi", "dinner-for-two", "kitchen-panda"])
def test_labels_never_overlap(tmp_path, capture, name):
    fig, _ = _png(open_scene(name), tmp_path, capture)
    fig.canvas.draw()
    for ax in fig.axes:
        boxes = _label_boxes(ax)
        assert len(boxes) >= 3
        for (a, ba), (b, bb) in itertools.combinations(boxes, 2):
            assert not ba.overlaps(bb), (name, a, b)


def test_a_stack_is_one_label_top_first(tmp_path, capture):
    fig, _ = _png(open_scene("hanoi:3"), tmp_path, capture)
    start = [t.get_text() for t in fig.axes[0].texts]
    assert "d1/d2/d3" in start


def test_the_legend_names_only_what_is_drawn(tmp_path, capture):
    fig, _ = _png(open_scene("stack"), tmp_path, capture)
    names = {t.get_text() for t in fig.legends[0].get_texts()}
    assert "object (tag colour)" in names and "hand path by step: dark first, light last" in names
    assert not names & {"container space", "arm: base, joints", "push", "where it failed"}
    fig, _ = _png(open_scene("shelf"), tmp_path, capture, disturb=1, seed=1)
    names = {t.get_text() for t in fig.legends[0].get_texts()}
    assert {"container space", "push"} <= names


def test_one_base_with_a_rail(tmp_path, capture):
    fig, _ = _png(open_scene("green-blocks-panda"), tmp_path, capture)
    for ax in fig.axes:       # the arm's base only: the scene's base marker gives way
        visible = [t for t in ax.texts if t.get_text() == "robot" and t.get_visible()]
        assert visible == []




def test_the_failure_is_marked_where_it_happened(tmp_path, capture):
    fig, report = _png(load_scene(FAR_PANDA), tmp_path, capture)
    assert not report.ok
    texts = [t.get_text() for t in fig.axes[1].texts]
    assert f"failed: {report.failure.check}" in texts
    assert "where it failed" in {t.get_text() for t in fig.legends[0].get_texts()}
