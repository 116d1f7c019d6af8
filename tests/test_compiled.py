"""The kernels built ahead of time (utamp.search.compiled) are the JIT's: same plans, same
expansions, same arm answers; a process that plans never imports numba; an edited kernel
is never run from an older build."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from utamp.examples.classic import domain_text, example
from utamp.search import compiled, solve

ROOT = Path(__file__).resolve().parent.parent
PAPER = ROOT / "bench" / "tasks" / "green-blocks"


def _need_build() -> None:
    """CI installs as README says, which builds the kernels: their absence is a failure
    there. Only a run that asks for the JIT (UTAMP_KERNELS=jit) skips, and says so."""
    if compiled.mode() == "jit":
        pytest.skip("UNTESTED: UTAMP_KERNELS=jit asks for numba's JIT alone")
    for fam in compiled.EXPORTS:
        assert compiled.uses_aot(fam), f"the {fam} kernels are not built: {compiled.family(fam)}"


def _tasks() -> list[tuple[str, str, str]]:
    """(name, domain, problem): PDDL texts of four generated families and the paper's
    Task 1."""
    out = [(name, *example(name)) for name in
           ("blocksworld:8:3", "gripper:6", "logistics:6:1", "visitall:5")]
    out.append(("green-blocks", (PAPER / "domain.pddl").read_text(),
                (PAPER / "problem.pddl").read_text()))
    return out


def _plans(tasks) -> list:
    """Status, plan and search counts of every task, both encodings, ff and add."""
    out = []
    for name, d, p in tasks:
        for enc in ("fdr", "strips"):
            for h in ("ff", "add"):
                r = solve(d, p, heuristic=h, encoding=enc)
                out.append([name, enc, h, r.status, r.plan, r.stats["expanded"],
                            r.stats["evaluated"], r.stats["generated"]])
    return out


def _arm_answers(args: dict) -> dict:
    """The arm kernels' answers on the chain and the inputs in ``args`` (JSON-able)."""
    from utamp.arm import kernels as K
    o, a, t, lo, up = (np.array(args[k], dtype=float) for k in ("o", "a", "t", "lo", "up"))
    seeds, goals = np.array(args["seeds"]), np.array(args["goals"])
    frames = np.empty((len(lo), 4, 4))
    return {"fwd": [K.forward(o, a, t, s, frames).tolist() for s in seeds],
            "ik": [[x.tolist() if hasattr(x, "tolist") else x
                    for x in K.solve_seeds(o, a, t, lo, up, g, seeds, 60, 1e-4, 1e-3, 1e-2)]
                   for g in goals],
            "track": [x.tolist() for x in K.track(o, a, t, lo, up, goals, seeds[0], 60, 1e-4,
                                                  1, 1e-3, 1e-2)],
            "sweeps": K.link_sweeps(o, a, t, seeds, np.full(len(lo), 0.05)).tolist()}


def _on_the_jit(helper: str, family: str, arg) -> object:
    """``helper(arg)`` of this module in a process on numba's JIT (UTAMP_KERNELS=jit)."""
    code = (f"import json, sys; sys.path.insert(0, {str(ROOT)!r}); "
            "from utamp.search import compiled; "
            f"assert not compiled.uses_aot({family!r}); "
            f"from tests.test_compiled import {helper}; "
            f"print(json.dumps({helper}(json.loads(sys.argv[1]))))")
    r = subprocess.run([sys.executable, "-c", code, json.dumps(arg)],
                       env=dict(os.environ, UTAMP_KERNELS="jit"), capture_output=True,
                       text=True, timeout=1200)
    assert r.returncode == 0, r.stderr[-2000:]
    return json.loads(r.stdout.strip().splitlines()[-1])


def test_ahead_of_time_and_jit_find_the_same_plans_with_the_same_expansions():
    _need_build()
    tasks = _tasks()
    want = _on_the_jit("_plans", "search", tasks)
    got = _plans(tasks)
    assert len(got) == len(want) == 20
    for g, w in zip(got, want, strict=True):
        assert g == w, (g[:3], g[3:], w[3:])
    assert all(g[3] == "solved" and g[4] for g in got)


def test_the_arm_kernels_ahead_of_time_answer_as_the_jit_does():
    """Forward kinematics, IK from several seeds, a tracked path and the links' sweep on
    the Panda's chain at random joint values: equal to the JIT's to 1e-12."""
    _need_build()
    from utamp.arm import kernels as K
    from utamp.arm.robot import arm_chain
    c = arm_chain("panda")
    rng = np.random.default_rng(7)
    seeds = rng.uniform(c.lower, c.upper, size=(6, len(c.lower)))
    frames = np.empty((len(c.lower), 4, 4))
    goals = np.stack([K.forward(c.origins, c.axes, c.tip,
                                rng.uniform(c.lower, c.upper), frames).copy()
                      for _ in range(4)])
    args = dict(o=c.origins.tolist(), a=c.axes.tolist(), t=c.tip.tolist(),
                lo=c.lower.tolist(), up=c.upper.tolist(), seeds=seeds.tolist(),
                goals=goals.tolist())
    want = _on_the_jit("_arm_answers", "arm", args)
    got = _arm_answers(args)
    assert set(got) == set(want)
    for key in want:
        np.testing.assert_allclose(_flat(got[key]), _flat(want[key]), rtol=0, atol=1e-12,
                                   err_msg=key)


def _flat(x) -> np.ndarray:
    """Every number of nested lists and tuples, in order."""
    if isinstance(x, (list, tuple)):
        parts = [_flat(v) for v in x]
        return np.concatenate(parts) if parts else np.zeros(0)
    return np.array([float(x)])


def test_a_planning_process_imports_no_numba():
    _need_build()
    code = ("import sys; from utamp.cli import main; "
            "code = main(['plan', '--example', 'gripper:3', '--quiet']); "
            "assert 'numba' not in sys.modules, 'numba was imported'; sys.exit(code)")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                       timeout=120)
    assert r.returncode == 0, r.stderr
    assert "(pick" in r.stdout


def test_an_edited_kernel_is_not_run_from_the_older_build(tmp_path):
    """A copy of the package with its builds, one kernel file changed by a comment: the
    loader sees the digest differ and says the JIT runs that family; the other family's
    build is still used."""
    _need_build()
    pkg = tmp_path / "site" / "utamp"
    shutil.copytree(ROOT / "utamp", pkg, ignore=shutil.ignore_patterns(
        "__pycache__", "*.nbi", "*.nbc"))
    assert list(pkg.glob("_aot_search*")), "the build was not copied"
    with open(pkg / "search" / "fdr_kernels.py", "a") as f:
        f.write("\n# an edit\n")
    code = "import json; from utamp.search import compiled; print(json.dumps(compiled.status()))"
    env = dict(os.environ, PYTHONPATH=str(pkg.parent))
    env.pop("UTAMP_KERNELS", None)
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                       env=env, cwd=tmp_path, timeout=120)
    assert r.returncode == 0, r.stderr
    st = json.loads(r.stdout)
    assert st["search"].startswith("JIT:") and "built from other source" in st["search"]
    assert st["arm"].startswith("ahead of time") and str(pkg) in st["arm"]
    env["UTAMP_KERNELS"] = "aot"          # demanding the build: an error that says why
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                       env=env, cwd=tmp_path, timeout=120)
    assert r.returncode != 0 and "built from other source" in r.stderr


def test_a_call_the_build_has_no_signature_for_is_caught_or_rerouted(monkeypatch):
    """int32 arrays where the build takes int64: under UTAMP_KERNELS_STRICT a TypeError
    naming the kernel and the types; without it, numba's dispatcher answers (the same)."""
    _need_build()
    from utamp.search import fdr_kernels as K
    eff = np.array([[0, 0, 1], [0, 1, 2]], dtype=np.int64)
    args64 = (eff, np.array([-1, -1], np.int64), np.array([0], np.int64),
              np.array([0, 3], np.int64))
    want = K.dtg_reachable(*args64)
    args32 = tuple(a.astype(np.int32) for a in args64)
    monkeypatch.setenv("UTAMP_KERNELS_STRICT", "1")
    with pytest.raises(TypeError, match=r"dtg_reachable: no compiled signature for "
                                        r"\(int32\[2d\]"):
        K.dtg_reachable(*args32)
    monkeypatch.setenv("UTAMP_KERNELS_STRICT", "0")
    assert np.array_equal(K.dtg_reachable(*args32), want)


def test_solve_still_names_the_function():
    """utamp.search.solve is the function, although a submodule of that name exists and
    the package's names load lazily."""
    import utamp.search
    import utamp.search.solve as also
    assert callable(utamp.search.solve) and utamp.search.solve is solve is also
    assert domain_text("gripper")


def test_without_a_c_compiler_the_build_says_so_in_one_line(tmp_path):
    """No C compiler (CC=/bin/false): the family is reported failed, in one line, no
    traceback, and nothing is left in the target folder (the JIT runs that family)."""
    code = ("import sys, json; from pathlib import Path; "
            "from utamp.build_kernels import build_parallel; "
            f"print(json.dumps(build_parallel(['arm'], Path({str(tmp_path)!r}), sys.stderr)))")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                       env=dict(os.environ, CC="/bin/false"), timeout=600)
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout) == {"arm": "failed (exit 1)"}
    assert "Traceback" not in r.stderr
    assert "utamp: building the arm kernels failed: " in r.stderr
    assert "numba compiles them at first use instead" in r.stderr
    assert not [p for p in tmp_path.iterdir() if p.stat().st_size]


def test_a_stale_build_in_the_package_gives_way_to_a_fresh_one_in_the_cache(tmp_path):
    """`utamp warm-up` on a read-only install builds into the user's cache folder; the
    loader takes that build when the package's own is stale (an edited arm kernel here,
    rebuilt into XDG_CACHE_HOME, as warm-up does where the package takes no file)."""
    _need_build()
    pkg = tmp_path / "site" / "utamp"
    shutil.copytree(ROOT / "utamp", pkg, ignore=shutil.ignore_patterns(
        "__pycache__", "*.nbi", "*.nbc"))
    with open(pkg / "arm" / "kernels.py", "a") as f:
        f.write("\n# an edit\n")
    env = dict(os.environ, PYTHONPATH=str(pkg.parent), XDG_CACHE_HOME=str(tmp_path / "cache"))
    env.pop("UTAMP_KERNELS", None)
    code = ("import json, sys; from utamp.search import compiled; "
            "from utamp.build_kernels import build_parallel; "
            "print(json.dumps(build_parallel(['arm'], compiled.build_folder(), None)))")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                       env=env, cwd=tmp_path, timeout=600)
    assert r.returncode == 0, r.stderr
    built = json.loads(r.stdout)["arm"]
    assert built.startswith(str(tmp_path / "cache" / "utamp")), built
    code = "import json; from utamp.search import compiled; print(json.dumps(compiled.status()))"
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                       env=env, cwd=tmp_path, timeout=120)
    st = json.loads(r.stdout)
    assert st["arm"] == f"ahead of time ({built})", st
    assert st["search"].startswith("ahead of time") and str(pkg) in st["search"]
