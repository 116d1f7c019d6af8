"""Write the shipped suites of ``utamp bench run`` (bench/suites/), or check them.

    python3 bench/make_suites.py [--check] [--ipc DIR]

- ``reference.txt``: the paper's two tasks as utamp exports them (bench/tasks/), the
  dinner-midstate replan and the five U-TAMP reference tasks (tests/data/reference);
- ``generated.txt``: the generated families of docs/benchmarks.md (bench/suites/generated/);
- ``ipc.txt``: the IPC tasks of bench/ipc-tasks.txt under ``$IPC``, a checkout of
  aibasel/downward-benchmarks (``--ipc DIR`` resolves each problem's domain file there).

``--check`` rewrites nothing and exits 1 when a shipped file differs from what it would
write (the tests run it: an export that changed with the domains must be regenerated).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
SUITES = HERE / "suites"
sys.path.insert(0, str(HERE))

from utamp.examples import classic  # noqa: E402

SIZES = {
    "blocksworld": [(n, (n, 1)) for n in [8, 12, 16, 20, 25, 30]],
    "gripper": [(n, (n,)) for n in [10, 20, 30, 40, 60]],
    "logistics": [(p, (c, 2, p, a, 3)) for c, p, a in
                  [(3, 6, 1), (4, 12, 2), (5, 20, 2), (6, 30, 3), (8, 40, 3)]],
    "visitall": [(n, (n, n, 2, 0.1, 4)) for n in [5, 7, 9, 12]],
}
REFERENCE = ["support", "support_1grasp", "container_nonmono", "hybrid_dinner_mini",
             "container_blocked"]


def files(ipc: Path | None) -> dict[Path, str]:
    """Every shipped file and the text it should hold."""
    from utamp.execution.problem import utamp_task
    from utamp.scene import load_scene, scene_path
    out: dict[Path, str] = {}
    ref = ["# The U-TAMP tasks of docs/benchmarks.md: the paper's two tasks (as utamp "
           "exports them),", "# the dinner-midstate replan, the five reference tasks.",
           "# Regenerate with python3 bench/make_suites.py."]
    for name in ("green-blocks", "dinner-for-two"):
        task = utamp_task(load_scene(scene_path(name)))
        out[HERE / "tasks" / name / "domain.pddl"] = task.domain
        out[HERE / "tasks" / name / "problem.pddl"] = task.problem
        ref.append(f"../tasks/{name}/problem.pddl")
    ref.append("../tasks/dinner-midstate/problem.pddl")
    ref += [f"../../tests/data/reference/reference-domain.pddl "
            f"../../tests/data/reference/{n}.pddl" for n in REFERENCE]
    out[SUITES / "reference.txt"] = "\n".join(ref) + "\n"
    gen = ["# Generated families of docs/benchmarks.md (utamp.examples.classic).",
           "# Regenerate with python3 bench/make_suites.py."]
    for fam, items in SIZES.items():
        out[SUITES / "generated" / f"{fam}-domain.pddl"] = classic.domain_text(fam)
        for size, args in items:
            out[SUITES / "generated" / f"{fam}-{size}.pddl"] = getattr(classic, fam)(*args)
            gen.append(f"generated/{fam}-domain.pddl generated/{fam}-{size}.pddl")
    out[SUITES / "generated.txt"] = "\n".join(gen) + "\n"
    if ipc is not None:
        from ipc_select import domain_file
        lines = ["# The IPC tasks of docs/benchmarks.md (bench/ipc-tasks.txt); set IPC to a",
                 "# checkout of aibasel/downward-benchmarks: IPC=DIR utamp bench run ..."]
        for raw in (HERE / "ipc-tasks.txt").read_text().splitlines():
            if not raw.strip() or raw.startswith("#"):
                continue
            rel = raw.split()[0]
            dom = domain_file(ipc / rel)
            if dom is None:
                raise SystemExit(f"make_suites: no domain file for {ipc / rel}")
            lines.append(f"$IPC/{dom.relative_to(ipc)} $IPC/{rel}")
        out[SUITES / "ipc.txt"] = "\n".join(lines) + "\n"
    return out


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--check", action="store_true")
    ap.add_argument("--ipc", type=Path)
    args = ap.parse_args()
    stale = []
    for path, text in files(args.ipc).items():
        if path.exists() and path.read_text() == text:
            continue
        if args.check:
            stale.append(path)
            continue
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text)
        print(f"wrote {path.relative_to(ROOT)}", file=sys.stderr)
    for p in stale:
        print(f"make_suites: {p.relative_to(ROOT)} is stale: run python3 bench/make_suites.py",
              file=sys.stderr)
    return 1 if stale else 0


if __name__ == "__main__":
    sys.exit(main())
