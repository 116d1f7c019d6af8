"""Top-down pictures of a scene: footprints coloured by kind, heights shaded, the hand's
path. matplotlib is optional (``pip install "utamp[sim]"``)."""

from __future__ import annotations

import re

import numpy as np

from ..execution import Solution
from ..geometry import Box, Pose

_COLOURS = {"blue": "#3b6fd8", "cyan": "#34c6d3", "green": "#3fae49", "red": "#d8463b",
            "orange": "#f0a030", "yellow": "#f2d43a", "glass": "#9fb7d9"}
_KIND = {"object": "#777777", "support": "#c9b48a", "space": "none", "table": "#eeeeee"}


def _corners(box_pose: Pose, size) -> np.ndarray:
    c = np.array([[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]]) * np.asarray(size) / 2
    return box_pose.apply(c)[:, :2]


def _colour(box: Box, tags: tuple[str, ...]) -> str:
    for t in tags:
        if t in _COLOURS:
            return _COLOURS[t]
    return _KIND[box.kind]


def draw_png(solution: Solution, path: str, final: bool = True) -> None:
    """Start (left) and end (right) of a solution, seen from above; the hand's path in the
    end view. Labels on every box, a legend, a 10 cm scale bar."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        from matplotlib.patches import Polygon
    except ImportError as exc:
        raise RuntimeError('pictures need matplotlib: pip install "utamp[sim]"') from exc
    scene = solution.scene
    tags = {i.name: i.tags for i in scene.items}
    boxes = scene.boxes
    tables = [t.box() for t in scene.of_kind("table")]
    allpts = np.concatenate([_corners(b.pose, b.size) for b in [*boxes, *tables]]
                            + [scene.robot_base[None, :2]])
    ext = allpts.max(axis=0) - allpts.min(axis=0) + 0.1
    h = 7.0
    w = max(4.0, min(9.0, h * ext[0] / ext[1] + 1.5))
    fig, axes = plt.subplots(1, 2 if final else 1, figsize=((2 if final else 1) * w, h + 0.6),
                             squeeze=False)
    views = [("start", {b.name: b.pose for b in boxes})]
    if final:
        views.append(("end", {**{b.name: b.pose for b in boxes}, **solution.final_poses}))
    zmax = max(float(b.pose.position[2] + b.size[2] / 2) for b in boxes)
    for ax, (title, poses) in zip(axes[0], views, strict=True):
        for t in tables:
            ax.add_patch(Polygon(_corners(t.pose, t.size), closed=True, fc="#f3f1ec",
                                 ec="#bbbbbb", lw=1))
        order = sorted(boxes, key=lambda b: (b.kind != "space", poses[b.name].position[2]))
        for b in order:
            if b.kind == "space" and "room" in tags.get(b.name, ()):
                continue
            poly = _corners(poses[b.name], b.size)
            top = float(poses[b.name].position[2] + b.size[2] / 2)
            shade = 0.45 + 0.55 * max(0.0, min(1.0, top / zmax)) if zmax > 0 else 1.0
            if b.kind == "space":
                ax.add_patch(Polygon(poly, closed=True, fc="none", ec="#555555", lw=0.8,
                                     ls="--"))
            else:
                ax.add_patch(Polygon(poly, closed=True, fc=_colour(b, tags.get(b.name, ())),
                                     ec="black", lw=0.6, alpha=shade))
            c = poses[b.name].position
            if b.kind == "object":      # objects labelled to the left, spaces to the right
                ax.annotate(b.name, (c[0], c[1]), xytext=(-4, 0), textcoords="offset points",
                            fontsize=6, ha="right", va="center")
            elif b.kind == "space" or not re.fullmatch(rf"{scene.tabletop_prefix}\d+", b.name):
                ax.annotate(b.name, (c[0], c[1]), xytext=(4, 0), textcoords="offset points",
                            fontsize=5, ha="left", va="center", color="#444444")
        if title == "end":
            for tr in solution.trajectories:
                if tr is not None:
                    ax.plot(tr.positions[:, 0], tr.positions[:, 1], lw=0.5, color="#aa3377",
                            alpha=0.6)
        rb = scene.robot_base
        ax.plot([rb[0]], [rb[1]], marker="s", ms=10, color="black")
        ax.annotate("robot", (rb[0], rb[1]), xytext=(6, 6), textcoords="offset points",
                    fontsize=8)
        pts = np.concatenate([_corners(b.pose, b.size) for b in [*boxes, *tables]]
                             + [rb[None, :2]])
        lo, hi = pts.min(axis=0) - 0.05, pts.max(axis=0) + 0.05
        ax.set_xlim(lo[0], hi[0])
        ax.set_ylim(lo[1], hi[1])
        ax.set_aspect("equal")
        ax.plot([lo[0] + 0.03, lo[0] + 0.13], [lo[1] + 0.03] * 2, color="black", lw=2)
        ax.annotate("10 cm", (lo[0] + 0.08, lo[1] + 0.04), ha="center", fontsize=7)
        ax.set_title(f"{scene.name}: {title}", fontsize=10)
        ax.set_xlabel("x (m), towards the robot →")
        ax.set_ylabel("y (m)")
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch
    handles = [Patch(fc=_KIND["object"], ec="black", label="object (tag colour)"),
               Patch(fc=_KIND["support"], ec="black", label="support / tabletop part"),
               Patch(fc="none", ec="#555555", ls="--", label="container space"),
               Line2D([0], [0], color="#aa3377", lw=1, label="hand path"),
               Patch(fc="white", ec="black", alpha=0.5, label="lighter = lower top")]
    fig.legend(handles=handles, loc="lower center", ncol=5, fontsize=8, frameon=False)
    fig.tight_layout(rect=(0, 0.06, 1, 1))
    fig.savefig(path, dpi=120)
    plt.close(fig)
