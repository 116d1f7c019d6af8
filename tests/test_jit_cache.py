"""The first run says it compiles; a read-only install keeps a working kernel cache."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from utamp.search import jit_notice

ROOT = Path(__file__).resolve().parent.parent


def test_quiet_keeps_a_cold_compile_silent_and_a_warm_run_says_nothing(tmp_path):
    """(The notice itself is checked on the read-only install below, also a cold run.)"""
    env = {**os.environ, "NUMBA_CACHE_DIR": str(tmp_path / "cache")}
    cmd = [sys.executable, "-m", "utamp.cli", "plan", "--example", "gripper:2", "--json"]
    cold = subprocess.run([*cmd, "--quiet"], capture_output=True, text=True, env=env,
                          timeout=600)
    assert cold.returncode == 0 and cold.stderr == "", cold.stderr
    warm = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=600)
    assert warm.returncode == 0 and "compil" not in warm.stderr, warm.stderr
    assert json.loads(warm.stdout)["stats"]["jit_s"] < json.loads(cold.stdout)["stats"]["jit_s"]


def _unshare() -> list[str] | None:
    """A private mount namespace (to mount the package read-only); as root, or as an
    unprivileged user where user namespaces are allowed."""
    exe = shutil.which("unshare")
    if exe is None:
        return None
    for flags in (["-m"], ["-rm"]):
        ok = subprocess.run([exe, *flags, "true"], capture_output=True)
        if ok.returncode == 0:
            return [exe, *flags]
    return None


def test_a_read_only_install_caches_in_a_per_user_folder_and_runs_warm(tmp_path):
    unshare = _unshare()
    if unshare is None:
        pytest.skip("no unshare with mount namespaces here: cannot mount read-only")
    pkg = tmp_path / "site"
    shutil.copytree(ROOT / "utamp", pkg / "utamp",
                    ignore=shutil.ignore_patterns("__pycache__", "*.nbi", "*.nbc"))
    home = tmp_path / "home"
    home.mkdir()
    env = {k: v for k, v in os.environ.items() if not k.startswith("NUMBA_")}
    env.update(PYTHONPATH=str(pkg), HOME=str(home), XDG_CACHE_HOME=str(home / ".cache"),
               UTAMP_PKG=str(pkg))
    script = ('mount --bind "$UTAMP_PKG" "$UTAMP_PKG" && '
              'mount -o remount,bind,ro "$UTAMP_PKG" && '
              f'exec {sys.executable} -m utamp.cli plan --example gripper:3 --json')
    runs = []
    for _ in range(2):
        out = subprocess.run([*unshare, "sh", "-c", script], capture_output=True, text=True,
                             env=env, timeout=900, cwd=tmp_path)
        assert out.returncode == 0, out.stderr
        runs.append(out)
    cold, warm = (json.loads(r.stdout)["stats"]["jit_s"] for r in runs)
    first = runs[0].stderr.splitlines()[0]
    assert first.startswith("utamp: compiling the planner's kernels, once: ~20 s")
    assert str(home / ".cache" / "numba") in first               # where it says it caches
    assert "search kernels compiled:" in runs[0].stderr
    assert "compil" not in runs[1].stderr, runs[1].stderr
    assert warm < cold / 4, (cold, warm)
    assert not list((pkg / "utamp").rglob("*.nbi"))               # nothing in the package
    assert list((home / ".cache" / "numba").rglob("*.nbi"))


def test_the_notice_is_off_unless_enabled():
    jit_notice.disable()
    with jit_notice.watch("search"):
        pass                                # no numba import, nothing printed
    assert jit_notice._STATE["stream"] is None
