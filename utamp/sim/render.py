"""Pictures of an execution: top-down PNG (start and end), animated GIF, and the final 3D
scene as GLB.

Top-down views: footprints coloured by tag (kind when untagged), lighter for lower tops,
container spaces dashed, solid walls dark, the hand's palm and fingers in magenta, its path,
the arm (when one moves the hand) as a line through its joints, labels, a legend and a
10 cm scale; the GLB holds the arm's link meshes. matplotlib (and pillow for the GIF) are optional:
``pip install "utamp[sim]"``; the GLB goes through trimesh.
"""

from __future__ import annotations

import numpy as np

from ..domains.vocabulary import ROOM_TAG
from ..geometry import Pose
from ..scene.model import Scene
from .checks import solids_of
from .hand import hand_parts
from .report import Report
from .world import box_corners, footprint

_COLOURS = {"blue": "#3b6fd8", "cyan": "#34c6d3", "green": "#3fae49", "red": "#d8463b",
            "orange": "#f0a030", "yellow": "#f2d43a", "glass": "#9fb7d9"}
_KIND = {"object": "#777777", "support": "#c9b48a", "space": "none", "table": "#f3f1ec",
         "wall": "#444444"}
HAND = "#c2185b"
ARM = "#4d4d4d"
PATH = "#aa3377"
PUSH = "#e66100"
FAIL = "#c62828"


def _step_colour(f: float):
    """The colour of the hand's path at fraction ``f`` of the plan (dark to light)."""
    from matplotlib import colormaps
    return colormaps["viridis"](0.05 + 0.85 * f)


def _plt():
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError as exc:
        raise RuntimeError('pictures need matplotlib: pip install "utamp[sim]"') from exc
    return plt


def _corners(box_pose: Pose, size) -> np.ndarray:
    """The footprint: convex hull of the 8 corners seen from above (a tilted or lying box
    has other corners outermost than its top face's)."""
    return np.array(footprint(box_corners(box_pose.position, box_pose.rotation,
                                          np.asarray(size, float))))


def _colour(kind: str, tags: tuple[str, ...]) -> str:
    for t in tags:
        if t in _COLOURS:
            return _COLOURS[t]
    return _KIND.get(kind, "#777777")


class _View:
    """One top-down axes: the fixed things drawn once, objects and hand redrawn."""

    def __init__(self, ax, scene: Scene):
        from matplotlib.patches import Polygon
        self.ax, self.scene, self.Polygon = ax, scene, Polygon
        self.drawn: set[str] = set()          # what the legend may name
        self.taken: list = []                 # label boxes placed, in display pixels
        fixed_labels: list = []
        self.tags = {i.name: i.tags for i in scene.items}
        self.size = {i.name: i.size for i in scene.items}
        solids = solids_of(scene)
        self.zmax = max([float(b.pose.position[2] + b.size[2] / 2) for b, _ in solids] + [1e-3])
        boxes = [b for b, _ in solids] + [i.box() for i in scene.of_kind("space")]
        pts = np.concatenate([_corners(b.pose, b.size) for b in boxes]
                             + [scene.robot_base[None, :2]])
        lo, hi = pts.min(axis=0) - 0.05, pts.max(axis=0) + 0.05
        for b, kind in solids:          # tables first, then the rest by height
            if kind == "table":
                ax.add_patch(Polygon(_corners(b.pose, b.size), closed=True,
                                     fc=_KIND["table"], ec="#bbbbbb", lw=1, zorder=0))
        for s in scene.of_kind("space"):
            if ROOM_TAG in s.tags:
                continue
            ax.add_patch(Polygon(_corners(s.pose, s.size), closed=True, fc="none",
                                 ec="#555555", lw=0.8, ls="--", zorder=1))
            self.drawn.add("space")
            fixed_labels.append((s.name, s.pose.position[:2], 5, "#444444"))
        for b, kind in solids:
            if kind in ("support", "wall"):
                self._box(b.pose, b.size, kind, self.tags.get(b.name.split("/")[0], ()),
                          zorder=2)
                self.drawn.add(kind)
                if kind == "support" and scene.table_of(b.name) is None:
                    fixed_labels.append((b.name, b.pose.position[:2], 5, "#444444"))
        rb = scene.robot_base
        if scene.robot.rail is not None:              # the rail the base slides along
            ax.plot([rb[0]] * 2, list(scene.robot.rail), color="black", lw=4, alpha=0.25,
                    solid_capstyle="butt", zorder=1)
        # the base where the scene puts it; an arm drawn in the view shows its own instead
        self.base = [*ax.plot([rb[0]], [rb[1]], marker="s", ms=10, color="black"),
                     ax.annotate("robot", (rb[0], rb[1]), xytext=(6, 6),
                                 textcoords="offset points", fontsize=8)]
        ax.set_xlim(lo[0], hi[0])
        ax.set_ylim(lo[1], hi[1])
        ax.set_aspect("equal")
        ax.plot([lo[0] + 0.03, lo[0] + 0.13], [lo[1] + 0.03] * 2, color="black", lw=2)
        ax.annotate("10 cm", (lo[0] + 0.08, lo[1] + 0.04), ha="center", fontsize=7)
        ax.set_xlabel("x (m), towards the robot →")
        ax.set_ylabel("y (m)")
        self.dynamic: list = []
        self.fixed_taken: list = []
        self.ready = False              # labels wait until the figure's layout is final
        self.pending: list = [(fixed_labels, False)]

    def finish(self) -> None:
        """The layout is final: place the labels asked for so far (the fixed ones first)."""
        self.ax.apply_aspect()
        self.ready = True
        pending, self.pending = self.pending, []
        for items, dynamic in pending:
            boxes = self.labels(items, dynamic)
            if not dynamic:
                self.fixed_taken += boxes

    def labels(self, items, dynamic: bool = True) -> list:
        """Names that never overlap: each tried beside its point at growing distances in
        eight directions, and placed where it meets no label placed before (a leader line
        to its point when it moved away). Returns the boxes taken (none yet before
        ``finish``)."""
        if not self.ready:
            self.pending.append((items, dynamic))
            return []
        ax = self.ax
        renderer = ax.figure.canvas.get_renderer()
        taken = self.taken
        out = []
        for text, xy, size, colour in items:
            placed = None
            for r in (6, 12, 20, 30, 42, 56):
                for dx, dy in ((1, 0), (-1, 0), (0, 1), (0, -1), (1, 1), (-1, 1), (1, -1),
                               (-1, -1)):
                    t = ax.annotate(
                        text, xy, xytext=(dx * r, dy * r), textcoords="offset points",
                        fontsize=size, color=colour, zorder=9,
                        ha="left" if dx > 0 else "right" if dx < 0 else "center",
                        va="bottom" if dy > 0 else "top" if dy < 0 else "center",
                        arrowprops={"arrowstyle": "-", "lw": 0.4, "color": "#666666",
                                    "shrinkA": 0, "shrinkB": 0} if r > 6 else None)
                    box = t.get_window_extent(renderer).padded(1)
                    if not any(box.overlaps(b) for b in taken):
                        placed = (t, box)
                        break
                    t.remove()
                if placed:
                    break
            if placed is None:             # crowded beyond reason: the nearest, as is
                t = ax.annotate(text, xy, xytext=(6, 0), textcoords="offset points",
                                fontsize=size, color=colour, zorder=9, va="center")
                placed = (t, t.get_window_extent(renderer))
            taken.append(placed[1])
            out.append(placed[1])
            if dynamic:
                self.dynamic.append(placed[0])
        return out

    def _box(self, pose: Pose, size, kind: str, tags, zorder: int = 3, **kw):
        top = float(pose.position[2] + np.abs(pose.rotation[2]) @ np.asarray(size) / 2)
        shade = 0.45 + 0.55 * max(0.0, min(1.0, top / self.zmax))
        p = self.Polygon(_corners(pose, size), closed=True, fc=_colour(kind, tags),
                         ec="black", lw=0.6, alpha=kw.pop("alpha", shade), zorder=zorder, **kw)
        self.ax.add_patch(p)
        return p

    def clear(self) -> None:
        for a in self.dynamic:
            a.remove()
        self.dynamic = []
        self.taken = list(self.fixed_taken)

    def objects(self, poses: dict[str, Pose], held: tuple[str, Pose] | None = None) -> None:
        """The objects, and their names: boxes stacked on one spot share one label, the
        top first."""
        items = sorted(poses.items(), key=lambda kv: kv[1].position[2])
        if held is not None:
            items.append(held)
        spots: dict[tuple, list] = {}
        for name, pose in items:
            p = self._box(pose, self.size[name], "object", self.tags.get(name, ()),
                          zorder=5 if held and name == held[0] else 3)
            self.dynamic.append(p)
            key = tuple(np.round(pose.position[:2] / 0.005).astype(int))   # 5 mm
            spots.setdefault(key, []).append((pose.position[2], name, pose.position[:2]))
        self.labels([("/".join(n for _, n, _ in sorted(group, reverse=True)), group[0][2], 6,
                      "black") for group in spots.values()])

    def hand(self, pose: Pose, grasp, size) -> None:
        for part in hand_parts(grasp, size):
            hp = pose @ part.offset
            p = self.Polygon(_corners(hp, part.size), closed=True, fc=HAND, ec="black",
                             lw=0.4, alpha=0.85, zorder=7)
            self.ax.add_patch(p)
            self.dynamic.append(p)

    def arm(self, points: np.ndarray | None) -> None:
        """The arm seen from above: its base, a line through its joints to the hand (the
        scene's base marker gives way: on a rail the arm's base is elsewhere)."""
        if points is None:
            return
        self.drawn.add("arm")
        for a in self.base:
            a.set_visible(False)
        (line,) = self.ax.plot(points[:, 0], points[:, 1], "-o", color=ARM, lw=3.0,
                               ms=3.5, alpha=0.75, zorder=8, solid_capstyle="round")
        (base,) = self.ax.plot(points[:1, 0], points[:1, 1], "s", color=ARM, ms=9,
                               zorder=8)
        self.dynamic += [line, base]

    def path(self, xy: np.ndarray, **kw) -> None:
        if len(xy):
            (line,) = self.ax.plot(xy[:, 0], xy[:, 1], lw=kw.pop("lw", 0.6), color=PATH,
                                   alpha=0.6, zorder=4, **kw)
            self.dynamic.append(line)


class _Layer(_View):
    """Artists drawn over a view and replaced every frame (the hand, the held object)."""

    def __init__(self, base: _View):
        self.ax, self.scene, self.Polygon = base.ax, base.scene, base.Polygon
        self.tags, self.size, self.zmax = base.tags, base.size, base.zmax
        self.view, self.drawn, self.base = base, base.drawn, base.base
        self.dynamic = []
        self.taken = list(base.taken)
        self.ready, self.pending = True, []

    @property
    def fixed_taken(self) -> list:
        """What a layer's labels avoid after each clear: all the view's, where they are."""
        return self.view.taken


def _legend(fig, drawn: set[str], ncol: int = 7) -> None:
    """A legend of what the pictures hold (``drawn``), nothing else."""
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch
    entries = [("object", Patch(fc=_KIND["object"], ec="black", label="object (tag colour)")),
               ("support", Patch(fc=_KIND["support"], ec="black", label="support")),
               ("wall", Patch(fc=_KIND["wall"], ec="black", label="container wall")),
               ("space", Patch(fc="none", ec="#555555", ls="--", label="container space")),
               ("hand", Patch(fc=HAND, ec="black", label="hand: palm, fingers")),
               ("path", Line2D([0], [0], color=PATH, lw=1, label="hand path")),
               ("steps", Line2D([0], [0], color=_step_colour(0.5), lw=1.5,
                                label="hand path by step: dark first, light last")),
               ("arm", Line2D([0], [0], color=ARM, lw=3, marker="o", ms=3.5,
                              label="arm: base, joints")),
               ("push", Line2D([0], [0], color=PUSH, lw=1.2, marker=">", label="push")),
               ("failure", Line2D([0], [0], color=FAIL, lw=0, marker="X", ms=9,
                                  label="where it failed")),
               ("object", Patch(fc="white", ec="black", alpha=0.5,
                                label="lighter = lower top"))]
    handles = [h for key, h in entries if key in drawn]
    fig.legend(handles=handles, loc="lower center", ncol=min(ncol, len(handles)),
               fontsize=8, frameon=False)


def _figsize(scene: Scene, panels: int) -> tuple[float, float]:
    pts = np.concatenate([_corners(b.pose, b.size) for b, _ in solids_of(scene)]
                         + [_corners(i.pose, i.size) for i in scene.of_kind("space")]
                         + [scene.robot_base[None, :2]])
    ext = pts.max(axis=0) - pts.min(axis=0) + 0.1
    h = 7.0
    return panels * max(4.0, min(9.0, h * ext[0] / ext[1] + 1.5)), h + 0.6


def _steps_path(view: _View, report: Report) -> None:
    """The hand's path in the end view, each motion coloured by its place in the plan,
    and, for plans of at most 24 steps, the step's number where the hand takes or leaves
    an object."""
    if all(tr is None for sol in report.solutions for tr in sol.trajectories):
        return
    steps = sum(len(sol.steps) for sol in report.solutions) or 1
    base, marks = 0, []
    for sol in report.solutions:
        for a, tr in zip(sol.actions, sol.trajectories, strict=True):
            if tr is None:
                continue
            f = (base + a.step) / max(steps - 1, 1)
            (line,) = view.ax.plot(tr.positions[:, 0], tr.positions[:, 1], lw=0.9,
                                   color=_step_colour(f), alpha=0.85, zorder=4)
            view.dynamic.append(line)
            marks.append((str(base + a.step + 1), a.hand_end.position[:2], 6, _step_colour(f)))
        base += len(sol.steps)
    view.drawn.add("steps")
    if steps <= 24:
        view.labels(marks)


def _failure_at(report: Report) -> np.ndarray | None:
    """Where the failure happened, seen from above: the hand at its last sample when
    recorded, else at the failing action's end."""
    f = report.failure
    if f is None or f.check in ("replan", "goal") and not f.objects:
        return None
    if report.frames:
        return report.frames[-1].hand.position[:2]
    sol = report.solutions[f.plan] if f.plan < len(report.solutions) else None
    if sol is not None and 0 <= f.action < len(sol.actions):
        return sol.actions[f.action].hand_end.position[:2]
    return None


def _arm_points(scene: Scene, q, base) -> np.ndarray | None:
    if q is None:
        return None
    from ..arm.robot import skeleton
    return skeleton(q, base, scene.base_yaw, scene.robot.model)


def _arm_at(scene: Scene, report: Report, last: bool) -> np.ndarray | None:
    """The arm at its first or last recorded configuration (None without an arm)."""
    paths = [p for _, _, p in report.joint_paths if len(p.q)]
    if not paths:
        return None
    p = paths[-1] if last else paths[0]
    k = -1 if last else 0
    return _arm_points(scene, p.q[k], p.base[k])


def draw_png(scene: Scene, report: Report, path: str) -> None:
    """Start (left) and end (right) of an execution seen from above, the hand's path in
    the end view, and the verdict in the title."""
    plt = _plt()
    fig, axes = plt.subplots(1, 2, figsize=_figsize(scene, 2), squeeze=False)
    start = _View(axes[0][0], scene)
    start.objects({i.name: i.pose for i in scene.of_kind("object")})
    start.arm(_arm_at(scene, report, last=False))
    axes[0][0].set_title(f"{scene.name}: start", fontsize=10)
    end_scene = report.final_scene or scene
    end = _View(axes[0][1], scene)
    end.objects({i.name: i.pose for i in end_scene.of_kind("object")})
    _steps_path(end, report)
    end.arm(_arm_at(scene, report, last=True))
    drawn = start.drawn | end.drawn | {"object"}
    for d in report.disturbances:
        if not d.obj:
            continue
        x, y = d.at
        axes[0][1].annotate(f"push {d.number}", (x, y), xytext=(x - d.shift[0] * 3,
                            y - d.shift[1] * 3), fontsize=7, color=PUSH, zorder=8,
                            arrowprops={"arrowstyle": "->", "color": PUSH, "lw": 1.2})
        drawn.add("push")
    at = _failure_at(report)
    if at is not None:
        axes[0][1].plot([at[0]], [at[1]], marker="X", ms=12, color=FAIL, mec="white",
                        mew=1.0, zorder=10)
        end.labels([(f"failed: {report.failure.check}", at, 7, FAIL)])
        drawn.add("failure")
    verdict = "ok" if report.ok else f"FAILED: {report.failure.check}"
    dist = f", {len(report.disturbances)} disturbances" if report.disturbances else ""
    axes[0][1].set_title(f"{scene.name}: end ({verdict}{dist})", fontsize=10)
    _legend(fig, drawn)
    fig.tight_layout(rect=(0, 0.06, 1, 1))
    start.finish()
    end.finish()
    fig.savefig(path, dpi=120, format="png")   # the option names the format, not the suffix
    plt.close(fig)


def draw_gif(scene: Scene, report: Report, path: str, frames: int = 200,
             fps: int = 15, progress=None) -> int:
    """The execution as an animated GIF of at most ``frames`` frames, evenly spaced over
    the checked samples (``report`` must come from ``execute(..., record=True)``); the
    title names the plan step being executed; ``progress(done, total)`` after each frame.
    Returns the number of frames written."""
    plt = _plt()
    try:
        from PIL import Image
    except ImportError as exc:
        raise RuntimeError('the GIF needs pillow: pip install "utamp[sim]"') from exc
    if not report.frames:
        raise ValueError("the report holds no frames: execute(..., record=True)")
    size_in = _figsize(scene, 1)
    fig, ax = plt.subplots(figsize=(size_in[0], size_in[1] + 0.6), dpi=80)
    view = _View(ax, scene)
    arm_moves = any(f.arm_q is not None for f in report.frames)
    _legend(fig, view.drawn | {"object", "hand", "path"} | ({"arm"} if arm_moves else set())
            | ({"push"} if report.disturbances else set()),
            ncol=max(2, int(size_in[0] / 2.2)))
    fig.tight_layout(rect=(0, 0.12, 1, 0.94))
    view.finish()
    title = fig.text(0.5, 0.99, "", ha="center", va="top", fontsize=9)
    # the fixed drawing is rendered once; each frame restores it and draws what moves
    fig.canvas.draw()
    background = fig.canvas.copy_from_bbox(fig.bbox)
    pick = np.unique(np.linspace(0, len(report.frames) - 1, frames).round().astype(int))
    hand_xy = np.array([f.hand.position[:2] for f in report.frames])
    sols = report.solutions
    steps = [sol.paper_plan() for sol in sols]
    layer = _Layer(view)
    shown = None
    images = []
    for n in pick:
        f = report.frames[n]
        if f.objects is not shown:                   # the objects moved: a new snapshot,
            view.clear()                             # drawn once into the background
            view.objects(f.objects)
            shown = f.objects
            fig.canvas.restore_region(background)
            for artist in view.dynamic:
                ax.draw_artist(artist)
            still = fig.canvas.copy_from_bbox(fig.bbox)
        layer.clear()
        if f.held is not None:
            layer.objects({f.held[0]: f.held[1]})
        size = view.size[f.held[0]] if f.held else np.full(3, 0.05)
        layer.hand(f.hand, f.grasp, size)
        layer.path(hand_xy[: n + 1])
        layer.arm(_arm_points(scene, f.arm_q, f.arm_base))
        a = sols[f.plan].actions[f.action]
        step = steps[f.plan][a.step] if a.step < len(steps[f.plan]) else ""
        title.set_text(f"{scene.name}: plan {f.plan}, action {f.action + 1}/"
                       f"{len(sols[f.plan].actions)}\n{a.kind} {step} "
                       f"(hand z = {f.hand.position[2]:.3f} m)")
        fig.canvas.restore_region(still)
        for artist in layer.dynamic:
            ax.draw_artist(artist)
        fig.draw_artist(title)
        w, h = fig.canvas.get_width_height()
        img = Image.frombuffer("RGBA", (w, h), bytes(fig.canvas.buffer_rgba()), "raw",
                               "RGBA", 0, 1)
        rgb = img.convert("RGB")
        if not images:        # the first frame holds every colour (the legend names them)
            images.append(rgb.convert("P", palette=Image.Palette.ADAPTIVE))
        else:                 # its palette for all: 20x faster than one palette a frame
            images.append(rgb.quantize(palette=images[0], dither=Image.Dither.NONE))
        if progress is not None:
            progress(len(images), len(pick))
    plt.close(fig)
    images[0].save(path, format="GIF", save_all=True, append_images=images[1:],
                   duration=int(1000 / fps), loop=0)
    return len(images)


def export_glb(scene: Scene, report: Report, path: str) -> None:
    """The final 3D scene (tables, supports, walls, objects and the hand at its last pose)
    as binary glTF through trimesh, for any 3D viewer; metres, z up."""
    import trimesh
    final = report.final_scene or scene
    tags = {i.name: i.tags for i in scene.items}
    out = trimesh.Scene()

    def add(name: str, pose: Pose, size, colour: str) -> None:
        m = trimesh.creation.box(extents=np.asarray(size, float), transform=pose.matrix())
        rgb = [int(colour[k:k + 2], 16) for k in (1, 3, 5)] if colour.startswith("#") \
            else [200, 200, 200]
        m.visual.face_colors = [*rgb, 255]
        out.add_geometry(m, node_name=name, geom_name=name)

    for b, kind in solids_of(final):
        add(b.name, b.pose, b.size, _colour(kind, tags.get(b.name.split("/")[0], ())))
    hand = _last_hand(report)
    if hand is not None:
        pose, grasp, size = hand
        for part in hand_parts(grasp, size):
            add(f"hand/{part.name}", pose @ part.offset, part.size, HAND)
    paths = [p for _, _, p in report.joint_paths if len(p.q)]
    if paths:
        _add_arm(out, scene, paths[-1].q[-1], paths[-1].base[-1])
    out.export(path, file_type="glb")


def _add_arm(out, scene: Scene, q, base) -> None:
    """The arm's collision meshes at configuration ``q`` (pybullet places them)."""
    import trimesh

    from ..arm.robot import RobotArm
    arm = RobotArm(scene.robot_base, yaw=scene.base_yaw, model=scene.robot.model)
    try:
        arm.move_base(base)
        arm.set_q(q)
        pb, c = arm.pb, arm.client
        for name, j in [(arm.model.base_link, -1), *arm.links.items()]:
            for shape in pb.getCollisionShapeData(arm.robot, j, physicsClientId=c):
                if shape[2] != pb.GEOM_MESH:
                    continue
                mesh = trimesh.load(shape[4].decode(), force="mesh")
                # a shape's frame is given in its link's inertial frame
                if j < 0:
                    pos, orn = pb.getBasePositionAndOrientation(arm.robot, physicsClientId=c)
                else:
                    pos, orn = pb.getLinkState(arm.robot, j, computeForwardKinematics=True,
                                               physicsClientId=c)[:2]
                T = np.eye(4)
                T[:3, :3] = np.array(pb.getMatrixFromQuaternion(orn)).reshape(3, 3)
                T[:3, 3] = pos
                local = np.eye(4)
                local[:3, :3] = np.array(pb.getMatrixFromQuaternion(shape[6])).reshape(3, 3)
                local[:3, 3] = shape[5]
                mesh.apply_transform(T @ local)
                mesh.visual.face_colors = [77, 77, 77, 255]
                out.add_geometry(mesh, node_name=f"arm/{name}", geom_name=f"arm/{name}")
    finally:
        arm.close()


def _last_hand(report: Report):
    if report.frames:
        f = report.frames[-1]
        size = next((i.size for i in (report.final_scene.items if report.final_scene else ())
                     if f.held and i.name == f.held[0]), np.full(3, 0.05))
        return f.hand, f.grasp, size
    for sol in reversed(report.solutions):
        if sol.actions:
            a = sol.actions[-1]
            size = next((i.size for i in sol.scene.items if i.name == a.obj), np.full(3, 0.05))
            return a.hand_end, a.grasp, size
    return None


__all__ = ["draw_gif", "draw_png", "export_glb"]
