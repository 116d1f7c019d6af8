"""The ``utamp`` command. Exit codes are documented in docs/cli.md (FD's where they exist)."""

from __future__ import annotations

import argparse
import dataclasses
import json
import math
import os
import signal
import sys
import time
from pathlib import Path

from . import errors as E
from . import limits

STATUS_EXIT = {"solved": E.EXIT_PLAN_FOUND, "unsolvable": E.EXIT_UNSOLVABLE,
               "timeout": E.EXIT_OUT_OF_TIME, "memory": E.EXIT_OUT_OF_MEMORY}


# utamp.run.METHODS, named here so that parsing the command line imports none of it
METHOD_CHOICES = ("utamp", "agnostic")

def _write_atomic(path: str, text: str) -> None:
    """Write all of ``text`` or nothing: a temporary file renamed into place. The file gets
    the mode an earlier file of that name had (:func:`_claim_outputs` noted it), else the
    mode a new file gets under the umask."""
    def write(tmp: str) -> None:
        with open(tmp, "w") as fh:
            fh.write(text)
    _produce_atomic(path, write)


class OutputError(E.PlanningError):
    """An output that could not be written where the user asked (exit 31)."""


def _produce_atomic(path: str, write) -> None:
    """``write(tmp)`` makes the file at a temporary path beside ``path``, which is then
    renamed into place (pictures and glTF too: a run stopped half-way leaves nothing)."""
    target = Path(path)
    if str(target) in _SPECIAL:       # /dev/null, a terminal, a pipe: written through
        try:
            write(str(target))
        except OSError as exc:        # /dev/full
            raise OutputError(f"could not write it: {exc.strerror or exc}",
                              str(target)) from None
        return
    import tempfile
    fd, tmp = tempfile.mkstemp(dir=target.parent if str(target.parent) else ".",
                               prefix=limits.temp_name(target), suffix=".tmp")
    os.close(fd)
    try:
        write(tmp)
        os.chmod(tmp, _OLD_MODES.get(str(target), _new_file_mode()))
        os.replace(tmp, target)
    except OSError as exc:             # a full disk, a folder gone: the place, not a bug
        Path(tmp).unlink(missing_ok=True)
        raise OutputError(f"could not write it: {exc.strerror or exc}; nothing was written",
                          str(target)) from None
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


_OLD_MODES: dict[str, int] = {}   # output path -> the mode of the file it replaces
_SPECIAL: set[str] = set()        # output paths that name a device or a pipe, not a file


def _new_file_mode() -> int:
    umask = os.umask(0)
    os.umask(umask)
    return 0o666 & ~umask


def _claim_outputs(verb: str, outputs: dict[str, str | None]) -> None:
    """Before any work: every output path (option -> path) must name a file in an existing
    folder, and no file left there by an earlier run survives this one (as Fast Downward's
    driver removes old plan files), so a failed run never leaves a stale output that reads
    as its own. Its mode is kept for the new file."""
    for opt, path in outputs.items():
        if not path:
            continue
        try:
            _claim(verb, opt, Path(path))
        except OSError as exc:     # a name too long, a folder we may not search
            raise SystemExit(f"utamp {verb}: {opt} {path}: {exc.strerror or exc}") from None


def _claim(verb: str, opt: str, p: Path) -> None:
    path = str(p)
    _OLD_MODES.pop(path, None)   # nothing from an earlier call in this process
    _SPECIAL.discard(path)
    if p.exists() and not p.is_dir() and not p.resolve().is_file():
        # a device or a pipe (/dev/null, /dev/stdout): never removed, written through
        if not os.access(p, os.W_OK):
            raise SystemExit(f"utamp {verb}: {opt} {path}: not writable")
        _SPECIAL.add(path)
        return
    parent = p.parent if str(p.parent) else Path(".")
    if not parent.is_dir():
        raise SystemExit(f"utamp {verb}: {opt} {path}: no such directory {str(parent)!r}")
    if p.is_dir():
        raise SystemExit(f"utamp {verb}: {opt} {path}: is a directory, not a file")
    try:                 # the folder takes a new file (the writer's temporary one)?
        import tempfile
        fd, probe = tempfile.mkstemp(dir=parent, prefix=limits.temp_name(p), suffix=".tmp")
        os.close(fd)
        os.unlink(probe)
    except OSError as exc:
        raise SystemExit(f"utamp {verb}: {opt} {path}: cannot write in {str(parent)!r}: "
                         f"{exc.strerror or exc}") from None
    if p.exists() or p.is_symlink():
        try:
            _OLD_MODES[path] = p.stat().st_mode & 0o7777
            p.unlink()
        except OSError as exc:
            raise SystemExit(f"utamp {verb}: {opt} {path}: cannot replace it: "
                             f"{exc.strerror}") from None


def _seconds(text: str) -> float:
    """A positive, finite number of seconds (argparse type)."""
    return _positive(text, "seconds")


def _lookahead(text: str) -> int:
    """Lookahead operators per relaxed-plan operator: a whole number from 0 to 100."""
    try:
        n = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a whole number, got {text!r}") from None
    if not 0 <= n <= 100:
        raise argparse.ArgumentTypeError(f"expected 0 to 100, got {n}")
    return n


def _seed(text: str) -> int:
    """A seed: a whole number from 0 to 2^31 - 1 (argparse type)."""
    try:
        n = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a whole number, got {text!r}") from None
    if not 0 <= n < 2**31:
        raise argparse.ArgumentTypeError(f"expected 0 to 2^31 - 1, got {n}")
    return n


def _megabytes(text: str) -> float:
    return _positive(text, "MiB")


def _positive(text: str, unit: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number of {unit}, got {text!r}") from None
    if not math.isfinite(value) or value <= 0:
        raise argparse.ArgumentTypeError(f"expected a positive, finite number of {unit}, "
                                         f"got {text!r}")
    return value


def _inputs(args) -> tuple[str, str, str]:
    """(domain, problem, label): files, or an example generated from the package."""
    if args.example:
        from .examples.classic import example
        if args.domain or args.problem:
            raise SystemExit("utamp plan: give either DOMAIN PROBLEM or --example, not both")
        try:
            d, p = example(args.example)
        except (KeyError, ValueError) as exc:
            raise SystemExit(f"utamp plan: bad --example {args.example!r}: {exc}") from None
        return d, p, f"example {args.example}"
    if not (args.domain and args.problem):
        raise SystemExit("utamp plan: give DOMAIN PROBLEM (or --example NAME[:SIZE[:SEED]])")
    return Path(args.domain), Path(args.problem), f"{args.problem}"


class _NoScipy:
    """An import hook that makes ``import scipy`` fail, for ``utamp plan`` only.

    numba's first compile or cache load probes for BLAS by importing scipy.linalg, which
    costs about 0.3 s of a 0.9 s ``utamp plan``; utamp's kernels use no BLAS, so the plan
    and translate commands tell numba there is none. Library users are not affected: the
    hook is installed by these commands alone, in their own process.
    """

    def find_spec(self, name, path=None, target=None):
        if name == "scipy" or name.startswith("scipy."):
            raise ImportError("scipy is not needed by utamp plan")
        return None


_OWN_PROCESS = {"yes": False}  # set by run(): the process is the command's own
_STARTED = {"at": time.perf_counter()}   # what --time-limit counts from (run() resets it)


def _time_left(args) -> float | None:
    """What is left of ``--time-limit`` (counted from the command's start), for the
    planner's own clean stop; at least a millisecond, so an expired limit stops it at once."""
    if getattr(args, "time_limit", None) is None:
        return None
    return max(1e-3, args.time_limit - (time.perf_counter() - _STARTED["at"]))


def _search_memory(args) -> float | None:
    """``--memory-limit`` bounds the whole process; the search's arrays get what the
    process does not already hold, so the search stops itself (with its statistics) before
    the watch in :mod:`utamp.limits` must end it."""
    if getattr(args, "memory_limit", None) is None:
        return None
    held = limits.rss_bytes()
    return max(1.0, args.memory_limit - (held or 0) / 2**20)


def _skip_scipy() -> None:
    if not _OWN_PROCESS["yes"] or "scipy" in sys.modules:
        return
    if not any(isinstance(f, _NoScipy) for f in sys.meta_path):
        sys.meta_path.insert(0, _NoScipy())


def cmd_plan(args) -> int:
    _claim_outputs("plan", {"--plan-file": args.plan_file})
    _skip_scipy()
    t_import = time.perf_counter()
    from .search import solve
    from .search.solve import solve_task
    t0 = time.perf_counter()
    import_s = t0 - t_import
    if args.sas:
        if args.domain or args.problem or args.example:
            raise SystemExit("utamp plan: --sas takes no DOMAIN PROBLEM or --example")
        from .search.sas import read_sas
        label = args.sas
        task = read_sas(args.sas)
        read_s = time.perf_counter() - t0
        res = solve_task(task, heuristic=args.heuristic, preferred=not args.no_preferred,
                         time_limit=_time_left(args), memory_limit_mb=_search_memory(args),
                         progress=not args.quiet, lookahead=args.lookahead)
        res.stats["parse_s"] = read_s
    else:
        domain, problem, label = _inputs(args)
        res = solve(domain, problem, heuristic=args.heuristic,
                    preferred=not args.no_preferred, time_limit=_time_left(args),
                    memory_limit_mb=_search_memory(args), progress=not args.quiet,
                    encoding=args.encoding, lookahead=args.lookahead)
    wall = time.perf_counter() - t0
    res.stats.update(import_s=import_s, kernels=_kernels_mode())
    if _OWN_PROCESS["yes"]:     # Python's start and the CLI's own imports (10 ms resolution)
        res.stats["startup_s"] = max(0.0, t_import - _STARTED["at"])
    if res.solved and args.plan_file:
        _write_atomic(args.plan_file, res.plan_text())
    if args.json:
        stats = {k: (float(v) if hasattr(v, "item") else v) for k, v in res.stats.items()}
        print(json.dumps({"status": res.status, "plan": res.plan, "plan_length": len(res.plan),
                          "stats": stats, "wall_s": wall}, sort_keys=True))
    else:
        if res.solved:
            sys.stdout.write(res.plan_text())
        s = res.stats
        if not args.quiet and "facts" not in s:   # stopped before the task was built
            print(f"task: {label}\nstatus: {res.status} ({s.get('reason', '')})",
                  file=sys.stderr)
        elif not args.quiet:
            lines = [f"task: {label}",
                     f"status: {res.status}" + (f" ({s['reason']})" if "reason" in s else ""),
                     f"ground: {s['facts']} facts, {s['ground_actions']} actions "
                     f"({s['reachable_actions']} reachable), encoding "
                     f"{s.get('encoding', 'sas')}"
                     + (f" ({s['variables']} variables)" if "variables" in s else "")
                     + (f"; {s['encoding_note']}" if "encoding_note" in s else ""),
                     f"time: parse {s['parse_s']:.3f}s, ground {s['ground_s']:.3f}s, "
                     f"translate {s.get('translate_s', 0.0):.3f}s, "
                     f"search {s.get('search_s', 0.0):.3f}s, kernel load "
                     f"{s.get('jit_s', 0.0):.3f}s ({s['kernels']}), imports "
                     f"{import_s:.3f}s"
                     + (f", start-up {s['startup_s']:.3f}s" if "startup_s" in s else "")
                     + f", total {wall + import_s + s.get('startup_s', 0.0):.3f}s"]
            if "expanded" in s:
                lines.append(f"search: expanded {s['expanded']}, evaluated {s['evaluated']}, "
                             f"generated {s['generated']}, dead ends {s.get('dead_ends', 0)}, "
                             f"{s.get('evals_per_s', 0.0):,.0f} evaluations/s")
            if res.solved:
                lines.append(f"plan length: {len(res.plan)}")
            print("\n".join(lines), file=sys.stderr)
        elif not res.solved:
            print(f"utamp: {_outcome(res, args)}", file=sys.stderr)
    return STATUS_EXIT[res.status]


def _kernels_mode() -> str:
    """How the search's kernels ran: "ahead of time" (built at install) or "numba JIT"."""
    from .search import compiled
    return "ahead of time" if compiled.uses_aot("search") else "numba JIT"


def _outcome(res, args) -> str:
    """One line on why no plan came back."""
    s = res.stats
    done = f"after {s.get('expanded', 0):,} expansions"
    if res.status == "memory":
        return (f"out of memory: the search would pass --memory-limit "
                f"{args.memory_limit:g} MB {done}")
    if res.status == "timeout":
        when = s["reason"].removeprefix("the time limit was reached ") if "reason" in s \
            else done
        return f"out of time: --time-limit {args.time_limit:g} s reached {when}"
    return f"{res.status}" + (f": {s['reason']}" if "reason" in s else "")


def cmd_translate(args) -> int:
    """Write the finite-domain task as Fast Downward's translator would (output.sas)."""
    _claim_outputs("translate", {"-o": args.output})
    _skip_scipy()
    from .search.fdr import translate
    from .search.ground import ground_actions
    from .search.pddl import load
    t0 = time.perf_counter()
    dom, prob = load(Path(args.domain), Path(args.problem))
    deadline = None if args.time_limit is None else _STARTED["at"] + args.time_limit
    try:
        task = translate(dom, ground_actions(dom, prob, deadline), deadline=deadline)
        E.check_deadline(deadline, "translating")
    except E.OutOfTime as exc:
        print(f"utamp: out of time: --time-limit {args.time_limit:g} s reached while "
              f"{exc.stage}", file=sys.stderr)
        return E.EXIT_OUT_OF_TIME
    _write_atomic(args.output, task.sas_text())
    st = task.stats
    print(f"wrote {args.output}: {task.n_vars} variables, {sum(task.ranges)} values, "
          f"{task.n_ops} operators, {len(task.mutexes)} mutex groups"
          + (f"; {task.unsolvable}" if task.unsolvable else "")
          + f" ({st.get('invariants', 0)} invariants; {time.perf_counter() - t0:.3f}s)",
          file=sys.stderr)
    return 0


def cmd_validate(args) -> int:
    from .search.pddl import load
    from .search.validate import validate_plan
    dom, prob = load(Path(args.domain), Path(args.problem))
    res = validate_plan(dom, prob, Path(args.plan))
    if res.valid:
        print(f"Plan valid: {res.steps} steps reach the goal")
        return 0
    print(f"Plan invalid: {res.message}")
    return E.EXIT_PLAN_INVALID


def _with_scene(name: str, work):
    """Load a scene and run ``work(scene)``; what perception cannot read (say, a tilted
    box) is an input error naming the scene file, like any other bad scene."""
    from .geometry import GeometryError
    from .scene import SceneError, open_scene
    scene = open_scene(name)
    path = scene.path
    try:
        return scene, work(scene)
    except GeometryError as exc:
        raise SceneError(str(path), "", str(exc)) from None


def cmd_solve(args) -> int:
    _claim_outputs(args.verb, {"--json": args.json})
    from .run import solve_scene
    t0 = time.perf_counter()
    scene, sol = _with_scene(args.scene, lambda sc: solve_scene(
        sc, time_limit=_time_left(args), progress=not args.quiet,
        method=getattr(args, "method", "utamp")))
    wall = time.perf_counter() - t0
    if sol.solved:
        sys.stdout.write("\n".join([*sol.plan, f"; cost = {len(sol.plan)} (unit cost)"]) +
                         "\n")
    if args.json:
        obj = sol.to_json()
        obj["wall_s"] = wall
        _write_atomic(args.json, json.dumps(obj, indent=1) + "\n")
    if not args.quiet:
        s = sol.stats
        moves = sum(a.kind in ("moveF", "moveH") for a in sol.actions)
        lines = [f"scene: {scene.name} ({scene.task.mode}): {scene.description}",
                 f"status: {sol.status}" + (f" ({s['reason']})" if "reason" in s else "")]
        if sol.solved:
            lines += ["plan (paper notation): " + " ".join(sol.paper_plan()),
                      f"plan length: {len(sol.plan)}; TAMP actions: {len(sol.actions)} "
                      f"({moves} spline trajectories)"]
        if "facts" in s:      # absent when the run stopped before the task was ground
            lines.append(f"ground: {s['facts']} facts, {s['ground_actions']} actions"
                         + (f" (up to the boxes' symmetry: {', '.join(s['symmetry'])}; "
                            "[task] symmetry = false plans every grasp and placement)"
                            if s.get("symmetry") else ""))
        if s.get("table_places"):
            kept, total = s["table_places"].split(" of ")
            lines.append(f"places: {kept} of the tables' {total} tabletop parts" + (
                " (those nearest the objects; all of them only when that finds no plan)"
                if kept != total else " (a first round on fewer found no plan)"))
        if s.get("objects_round"):
            moved, total = s["objects_round"].split(" of ")
            lines.append(f"objects: planned with {moved} of the {total} movable" + (
                " (those the goal involves and those in their way; all of them only when "
                "that finds no plan)" if moved != total else
                " (a first round moving fewer found no plan)"))
        if s.get("agenda_stages"):
            lines.append(f"goal agenda: {s['agenda_stages']} stages, bottom up")
        if s.get("lookaheads"):
            lines.append(f"lookahead: {s['lookaheads']} lookahead states; the plan "
                         f"shortened from {s.get('plan_found', len(sol.plan))} steps")
        if s.get("method") == "agnostic":
            lines.append(f"agnostic: {s['rounds']} rounds of plan, refine and learn, "
                         f"{s['candidates']} candidate actions checked in the simulator, "
                         f"{s['learned']} facts learned; search {s['search_s']:.3f}s, "
                         f"refinement {s['refine_s']:.3f}s")
        lines.append(f"time: perceive+PDDL {s.get('perceive_s', 0.0):.3f}s, parse "
                     f"{s.get('parse_s', 0.0):.3f}s, ground {s.get('ground_s', 0.0):.3f}s, "
                     f"search {s.get('search_s', 0.0):.3f}s, motion "
                     f"{s.get('execution_s', 0.0):.3f}s, kernel load {s.get('jit_s', 0.0):.3f}s "
                     f"({_kernels_mode()}), "
                     f"total {wall:.3f}s")
        print("\n".join(lines), file=sys.stderr)
    elif not sol.solved:              # quiet, but a failure is still said, on one line
        why = sol.stats.get("reason")
        print(f"utamp: {sol.status}" + (f": {why}" if why else ""), file=sys.stderr)
    return STATUS_EXIT[sol.status]


def cmd_simulate(args) -> int:
    from .run import METHODS, execute, solve_scene
    if args.disturb < 0:
        print("utamp simulate: --disturb must be at least 0", file=sys.stderr)
        return E.EXIT_USAGE
    if args.disturb and not METHODS[args.method].continues:
        print("utamp simulate: --disturb replans with U-TAMP; it needs --method utamp",
              file=sys.stderr)
        return E.EXIT_USAGE
    _claim_outputs("simulate", {f"--{o}": getattr(args, o) for o in ("png", "gif", "glb",
                                                                       "html", "json")})
    if args.png or args.gif:        # said before the run, not after it (GLB needs neither)
        import importlib.util
        missing = [m for m in ("matplotlib", "PIL") if importlib.util.find_spec(m) is None]
        if missing:
            print("utamp simulate: --png and --gif need matplotlib and pillow: pip install "
                  "'utamp[sim]'", file=sys.stderr)
            return E.EXIT_USAGE
    def plan(sc):
        if args.no_arm:           # the floating hand alone: planned for it too
            sc = dataclasses.replace(sc, robot=dataclasses.replace(sc.robot, model="none"))
        return solve_scene(sc, time_limit=_time_left(args), method=args.method)

    scene, sol = _with_scene(args.scene, plan)
    scene = sol.scene
    if not sol.solved:
        why = sol.stats.get("reason")
        print(f"utamp: {sol.status}: " + (why if why else "nothing to simulate"),
              file=sys.stderr)
        return STATUS_EXIT[sol.status]

    def show(done: int, total: int) -> None:
        if done % max(1, total // 10) == 0 or done == total:
            print(f"executing: {done}/{total} actions", file=sys.stderr, flush=True)

    report = execute(scene, sol, disturb=args.disturb, seed=args.seed,
                     time_limit=args.replan_limit, record=bool(args.gif or args.html),
                     progress=None if args.quiet else show, arm=not args.no_arm)
    print(f"{scene.name}: plan of {len(sol.plan)} steps, {len(sol.actions)} TAMP actions")
    print(report.summary())
    if args.disturb:
        print(f"goal reached: {'yes' if report.goal_reached else 'no'}")
    if args.json:
        _write_atomic(args.json, json.dumps(report.to_json(), indent=1) + "\n")
        print(f"wrote {args.json}")
    from .sim import render
    try:
        if args.png:
            _produce_atomic(args.png, lambda tmp: render.draw_png(scene, report, tmp))
            print(f"wrote {args.png}")
        if args.gif:
            if not args.quiet:
                print(f"drawing {args.gif} ...", file=sys.stderr, flush=True)
            frames = []

            def drawn(done: int, total: int) -> None:
                if not args.quiet and (done == total or done % max(1, total // 4) == 0):
                    print(f"drawing {args.gif}: {done}/{total} frames", file=sys.stderr,
                          flush=True)
            _produce_atomic(args.gif, lambda tmp: frames.append(
                render.draw_gif(scene, report, tmp, progress=drawn)))
            print(f"wrote {args.gif} ({frames[0]} frames)")
        if args.glb:
            _produce_atomic(args.glb, lambda tmp: render.export_glb(scene, report, tmp))
            print(f"wrote {args.glb}")
        if args.html:
            from .sim import replay
            _produce_atomic(args.html, lambda tmp: replay.write_html(scene, report, tmp))
            print(f"wrote {args.html} ({len(report.frames)} samples; open it in a browser)")
    except RuntimeError as exc:   # matplotlib missing
        print(f"utamp simulate: {exc}", file=sys.stderr)
        return E.EXIT_USAGE
    if report.ok:
        return 0
    if report.failure.check == "replan":
        failed = [r.status for r in (*report.replans, *report.arm_replans)
                  if r.status != "solved"]
        status = failed[-1] if failed else "unsolvable"
        return STATUS_EXIT.get(status, E.EXIT_UNSOLVABLE)
    return E.EXIT_PLAN_INVALID


def cmd_demo(args) -> int:
    args.scene = "green-blocks"
    return cmd_solve(args)


def cmd_scenes(args) -> int:
    """What a user can name without writing a file: scenes, families, arms."""
    from .scene import load_scene, scene_path, shipped_scenes
    from .scene.benchmarks import BENCHMARKS
    from .scene.robots import NO_ARM, arm_model, arm_names
    rows = []
    for name in shipped_scenes():
        sc = load_scene(scene_path(name))           # the loader's defaults, not a copy
        robot = "hand" if sc.robot.model == NO_ARM else sc.robot.model
        rows.append((name, sc.task.mode, robot, " ".join(sc.description.split())))
    w = max(len(r[0]) for r in rows)
    print("shipped scenes (utamp solve NAME, utamp simulate NAME):")
    for name, mode, robot, desc in rows:
        short = desc if len(desc) <= 72 else desc[:69].rsplit(" ", 1)[0] + " ..."
        print(f"  {name:<{w}}  {mode:<9} {robot:<6} {short}")
    print("benchmark families (NAME:SIZE, and NAME:SIZE:SEED where seeded):")
    for name, b in BENCHMARKS.items():
        seeded = ", seeded" if b.seeded else ""
        print(f"  {name:<{w}}  {b.sizes[0]}-{b.sizes[1]} {b.what} (reference "
              f"{b.default}{seeded})")
    print("arms ([robot] model):")
    for name in arm_names():
        desc = "the floating hand alone" if name == NO_ARM else arm_model(name).description
        print(f"  {name:<{w}}  {desc}")
    return 0


def cmd_warm_up(args) -> int:
    """Make every kernel family ready: built ahead of time where the install did not (or
    its source changed since), else compiled into numba's cache, so no run compiles."""
    from .search import compiled
    t0 = time.perf_counter()
    say = (lambda m: None) if args.quiet else (lambda m: print(m, file=sys.stderr, flush=True))
    todo = [] if args.jit else [f for f in compiled.EXPORTS if not compiled.uses_aot(f)]
    if todo and compiled.mode() != "jit":
        from .build_kernels import build_parallel, writable_target
        target = writable_target()
        say(f"utamp: building the {' and '.join(todo)} kernels ahead of time into {target} "
            f"(about 30 s)")
        build_parallel(todo, target, None if args.quiet else sys.stderr)
    status = compiled.status()
    if todo:   # a process cannot load a module again once it has: a fresh one looks
        import subprocess
        probe = subprocess.run([sys.executable, "-c", "import json; from utamp.search import "
                                "compiled; print(json.dumps(compiled.status()))"],
                               capture_output=True, text=True)
        if probe.returncode == 0:
            status = json.loads(probe.stdout)
    from .arm import available
    arm_ok = available() is None
    lines = []
    for fam, how in status.items():
        if fam == "arm" and not arm_ok:
            lines.append(f"  arm: {how} (the arm itself needs {available()})")
            continue
        if how.startswith("JIT"):     # no build here: numba compiles them now, once
            from .search.jit_notice import cache_folder
            if fam == "search":
                from .search import fdr, lazy_search
                fdr.warm_up()
                lazy_search.warm_up()
            else:
                from .arm.robot import warm_kernels
                warm_kernels()
            how += f"; compiled by numba into {cache_folder()}"
        lines.append(f"  {fam}: {how}")
    say(f"utamp: every kernel is ready ({time.perf_counter() - t0:.1f} s):\n" + "\n".join(lines))
    return 0


def cmd_export(args) -> int:
    from .execution.problem import utamp_task
    out = Path(args.output)
    try:
        if out.exists() and not out.is_dir():
            raise SystemExit(f"utamp export-pddl: -o {out}: is a file, not a directory")
    except OSError as exc:
        raise SystemExit(f"utamp export-pddl: -o {out}: {exc.strerror or exc}") from None
    if not out.is_dir():            # made before the work, so that a place we may not
        try:                        # write in is said at once
            out.mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            raise SystemExit(f"utamp export-pddl: -o {out}: cannot make the folder: "
                             f"{exc.strerror or exc}") from None
    for name in ("domain.pddl", "problem.pddl"):
        _claim_outputs("export-pddl", {"-o": str(out / name)})
    scene, task = _with_scene(args.scene, utamp_task)
    _write_atomic(str(out / "domain.pddl"), task.domain)
    _write_atomic(str(out / "problem.pddl"), task.problem)
    print(f"wrote {out / 'domain.pddl'} and {out / 'problem.pddl'} ({scene.name})")
    return 0


def _method_option(p: argparse.ArgumentParser) -> None:
    p.add_argument("--method", choices=METHOD_CHOICES, default="utamp",
                   help="utamp: motion constraints as symbols (the paper's method); "
                        "agnostic: plan without them, refine in the simulator, learn what "
                        "failed and replan (the baseline; docs/benchmarks-tamp.md)")


def _limit_options(p: argparse.ArgumentParser) -> None:
    p.add_argument("--time-limit", type=_seconds, metavar="S",
                   help="seconds for the whole run, start-up included (exit 23 when hit)")
    p.add_argument("--memory-limit", type=_megabytes, metavar="MB",
                   help="resident memory of the whole run in MiB (exit 22 when hit)")


def build_parser(verb: str | None = None) -> argparse.ArgumentParser:
    """The parser; given the ``verb`` that runs, verbs with costly options (``bench``)
    are added by name and help alone."""
    from .search.registry import REGISTRY as HEURISTIC_REGISTRY
    ap = argparse.ArgumentParser(prog="utamp", description="Unified task and motion planning.")
    from . import __version__
    ap.add_argument("--version", action="version", version=f"utamp {__version__}")
    sub = ap.add_subparsers(dest="verb", required=True)
    p = sub.add_parser("plan", help="plan for a PDDL domain and problem (lazy GBFS, h_FF)")
    p.add_argument("domain", nargs="?", help="domain file")
    p.add_argument("problem", nargs="?", help="problem file")
    p.add_argument("--example", metavar="NAME[:SIZE[:SEED]]",
                   help="solve a generated example: blocksworld, gripper, logistics, visitall")
    p.add_argument("--sas", metavar="FILE", help="plan for a Fast Downward translator output "
                                                 "(output.sas) instead of PDDL")
    p.add_argument("--plan-file", metavar="F", help="also write the plan to F (IPC format)")
    p.add_argument("--heuristic", choices=list(HEURISTIC_REGISTRY), default="ff",
                   help="; ".join(f"{n}: {h.summary}" for n, h in HEURISTIC_REGISTRY.items()))
    p.add_argument("--encoding", choices=["fdr", "strips"], default="fdr",
                   help="task the search runs on: finite-domain variables as Fast Downward's "
                        "translator builds them (default), or STRIPS with complement facts")
    p.add_argument("--no-preferred", action="store_true", help="do not use preferred operators")
    p.add_argument("--lookahead", type=_lookahead, default=0, metavar="K",
                   help="YAHSP's lookahead states, at most K operators per relaxed-plan "
                        "operator, and the plan shortened (h_FF only; default 0: Fast "
                        "Downward's search exactly; scenes use 2)")
    _limit_options(p)
    p.add_argument("--quiet", action="store_true", help="no progress or summary on stderr")
    p.add_argument("--json", action="store_true", help="print status, plan and statistics "
                                                       "as one JSON object")
    p.set_defaults(func=cmd_plan)
    tr = sub.add_parser("translate", help="write the finite-domain task as Fast Downward's "
                        "translator does (output.sas)")
    tr.add_argument("domain")
    tr.add_argument("problem")
    tr.add_argument("-o", "--output", default="output.sas", metavar="FILE")
    _limit_options(tr)
    tr.set_defaults(func=cmd_translate)
    v = sub.add_parser("validate", help="check a plan by replaying it on the lifted actions")
    v.add_argument("domain")
    v.add_argument("problem")
    v.add_argument("plan")
    v.set_defaults(func=cmd_validate)
    so = sub.add_parser("solve", help="perceive a scene, plan its task (U-TAMP)")
    so.add_argument("scene", help="a scene file (.toml) or a shipped scene's name")
    so.add_argument("--json", metavar="FILE", help="write plan and statistics as JSON")
    _method_option(so)
    _limit_options(so)
    so.add_argument("--quiet", action="store_true")
    so.set_defaults(func=cmd_solve)
    de = sub.add_parser("demo", help="solve the paper's Task 1 (green-blocks) end to end")
    de.add_argument("--json", metavar="FILE", help="write plan, TAMP actions, trajectories")
    _limit_options(de)
    de.add_argument("--quiet", action="store_true")
    de.set_defaults(func=cmd_demo)
    si = sub.add_parser("simulate", help="solve a scene, execute and verify the solution")
    si.add_argument("scene")
    si.add_argument("--png", metavar="FILE", help="top-down picture of start and end")
    si.add_argument("--gif", metavar="FILE", help="animation of the execution, top-down")
    si.add_argument("--glb", metavar="FILE", help="the final 3D scene (binary glTF)")
    si.add_argument("--html", metavar="FILE", help="a 3D replay in the browser: one "
                    "self-contained page (play, pause, a timeline, the plan's steps)")
    si.add_argument("--json", metavar="FILE", help="the report: verdict, checks, failure, "
                    "disturbances and replans, every executed plan, the arm's joint "
                    "trajectories")
    si.add_argument("--disturb", type=int, default=0, metavar="N",
                    help="push an object N times between actions, then replan")
    si.add_argument("--seed", type=_seed, default=0,
                    help="seed of the disturbances (0 to 2^31 - 1)")
    si.add_argument("--replan-limit", type=_seconds, default=10.0, metavar="S",
                    help="search time limit of each replan (default 10)")
    si.add_argument("--no-arm", action="store_true",
                    help="check the floating hand only, even where the scene has an arm "
                         "(docs/arm.md)")
    _limit_options(si)
    si.add_argument("--quiet", action="store_true", help="no progress on stderr")
    _method_option(si)
    si.set_defaults(func=cmd_simulate)
    ex = sub.add_parser("export-pddl", help="write a scene's task as domain.pddl/problem.pddl")
    ex.add_argument("scene")
    ex.add_argument("-o", "--output", required=True, metavar="DIR")
    ex.set_defaults(func=cmd_export)
    sc = sub.add_parser("scenes", help="list the shipped scenes, the benchmark families "
                        "and the arms (utamp solve NAME, NAME:SIZE, [robot] model)")
    sc.set_defaults(func=cmd_scenes)
    wu = sub.add_parser("warm-up", help="make every kernel ready: build them ahead of time "
                        "where the install did not (~30 s), or compile them into numba's "
                        "cache where no C compiler is found")
    wu.add_argument("--quiet", action="store_true")
    wu.add_argument("--jit", action="store_true",
                    help="fill numba's cache only (for UTAMP_KERNELS=jit), build nothing")
    wu.set_defaults(func=cmd_warm_up)
    from .bench.cli import add_parser as add_bench
    add_bench(sub, full=verb in (None, "bench"))
    return ap


_OUTPUT_OPTIONS = ("plan_file", "output", "json", "png", "gif", "glb", "html")


EXIT_PIPE_CLOSED = 141    # 128 + SIGPIPE: what a shell reports for a C tool in its place


def _guarded(work) -> int:
    """``work()``'s exit code, with every user-facing failure turned into one line on
    stderr and its documented code."""
    try:
        code = work()
        if limits.was_interrupted():   # the KeyboardInterrupt was swallowed on its way
            raise KeyboardInterrupt
        return code
    except E.PlanningError as exc:
        print(f"utamp: error: {exc.format()}", file=sys.stderr)
        return exc.exit_code
    except SystemExit as exc:
        if isinstance(exc.code, str):
            print(exc.code, file=sys.stderr)
            return E.EXIT_USAGE
        raise
    except KeyboardInterrupt:
        print("utamp: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:      # the reader left (`utamp scenes | head -1`): as SIGPIPE
        try:                     # would end a C tool, quietly; and no second error when
            devnull = os.open(os.devnull, os.O_WRONLY)    # Python flushes at exit
            os.dup2(devnull, sys.stdout.fileno())
        except (OSError, ValueError):
            pass
        return EXIT_PIPE_CLOSED
    except Exception as exc:    # a bug of ours: one line, never a traceback
        if limits.was_interrupted():
            print("utamp: interrupted", file=sys.stderr)
            return 130
        if os.environ.get("UTAMP_TRACEBACK"):
            raise
        where = _origin(exc)
        text = (str(exc).splitlines() or [""])[0]
        text = text if len(text) <= 200 else text[:200] + "..."
        print(f"utamp: internal error: {type(exc).__name__}: {text} ({where}); please report "
              "it with the command and its input (UTAMP_TRACEBACK=1 prints the traceback)",
              file=sys.stderr)
        return E.EXIT_CRITICAL


def _origin(exc: BaseException) -> str:
    """Where an exception was raised: the innermost frame's file:line."""
    tb = exc.__traceback__
    while tb is not None and tb.tb_next is not None:
        tb = tb.tb_next
    if tb is None:
        return "unknown place"
    return f"{Path(tb.tb_frame.f_code.co_filename).name}:{tb.tb_lineno}"


def main(argv: list[str] | None = None) -> int:
    """The command. In its own process (:func:`run`) a run with ``--time-limit`` or
    ``--memory-limit`` is watched by a parent process (:mod:`utamp.limits`), so the limits
    bind start-up, parsing, scene loading and compiled code too; called from Python, the
    limits are the planner's own checks."""
    if not _OWN_PROCESS["yes"]:
        _STARTED["at"] = time.perf_counter()
    if argv is not None and any("\x00" in a for a in argv):   # only from Python: no
        print("utamp: error: an argument holds a NUL byte, which no file name or value "
              "can", file=sys.stderr)                            # process receives one
        return E.EXIT_USAGE
    parsed: list = []

    def parse() -> int:
        args = sys.argv[1:] if argv is None else argv
        if not args:               # `utamp` alone: the help, as a usage error
            build_parser().print_help(sys.stderr)
            return E.EXIT_USAGE
        verb = args[0] if not args[0].startswith("-") else None
        parsed.append(build_parser(verb).parse_args(argv))
        return 0

    code = _guarded(parse)
    if not parsed:
        return code
    args = parsed[0]
    notice = not getattr(args, "quiet", False)
    if notice:
        from .search import jit_notice
        jit_notice.enable()
    try:
        time_limit = getattr(args, "time_limit", None)
        memory_limit = getattr(args, "memory_limit", None)
        if _OWN_PROCESS["yes"] and (time_limit or memory_limit) and limits.can_supervise():
            outputs = [v for o in _OUTPUT_OPTIONS
                       if isinstance(v := getattr(args, o, None), str)]
            return limits.supervised(lambda: _guarded(lambda: args.func(args)),
                                     started=_STARTED["at"], time_limit=time_limit,
                                     memory_mb=memory_limit, outputs=outputs)
        return _guarded(lambda: args.func(args))
    finally:
        if notice:       # called from Python, the notice must not outlive the call (its
            jit_notice.disable()   # stream may be gone: a test's captured stderr)


def _quiet_interrupts(unraisable) -> None:
    """A Ctrl-C that lands in a callback from C (llvmlite's cache hooks) cannot propagate;
    Python would print its traceback. The interrupt is noted (``limits.was_interrupted``)
    and reported once, as every interrupt is."""
    if isinstance(unraisable.exc_value, KeyboardInterrupt):
        return
    sys.__unraisablehook__(unraisable)


def run() -> None:
    """The console script: ``main`` in a process of its own."""
    _STARTED["at"] = limits.process_start()
    # nothing utamp runs uses a threaded BLAS; OpenBLAS's thread pool alone costs 0.15 s of
    # CPU at numpy's import, every process (a sweep runs one per core)
    for var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS"):
        os.environ.setdefault(var, "1")
    signal.signal(signal.SIGINT, limits.interrupt_once)
    sys.unraisablehook = _quiet_interrupts
    _OWN_PROCESS["yes"] = True
    sys.exit(main())


if __name__ == "__main__":
    run()
