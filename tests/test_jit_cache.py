"""Where numba's JIT runs the kernels (no ahead-of-time build: UTAMP_KERNELS=jit here), the
first run says it compiles and why; a read-only install keeps a working kernel cache."""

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
CACHE_AT_START = os.environ.get("NUMBA_CACHE_DIR")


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


def test_cold_runs_quiet_is_silent_and_a_read_only_install_caches_per_user(tmp_path):
    """Two cold compiles side by side (one core each): ``--quiet`` keeps a cold compile
    silent and the warm run after it says nothing; a read-only install (mounted so in a
    private mount namespace) says it compiles, caches in the user's folder, and runs warm
    the second time."""
    env_quiet = {**os.environ, "NUMBA_CACHE_DIR": str(tmp_path / "cache"),
                 "UTAMP_KERNELS": "jit"}
    cmd = [sys.executable, "-m", "utamp.cli", "plan", "--example", "gripper:2", "--json"]
    quiet = subprocess.Popen([*cmd, "--quiet"], stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE, text=True, env=env_quiet)
    unshare = _unshare()
    if unshare is not None:
        pkg = tmp_path / "site"
        shutil.copytree(ROOT / "utamp", pkg / "utamp",
                        ignore=shutil.ignore_patterns("__pycache__", "*.nbi", "*.nbc"))
        home = tmp_path / "home"
        home.mkdir()
        env = {k: v for k, v in os.environ.items() if not k.startswith("NUMBA_")}
        env.update(PYTHONPATH=str(pkg), HOME=str(home), XDG_CACHE_HOME=str(home / ".cache"),
                   UTAMP_PKG=str(pkg), UTAMP_KERNELS="jit")
        script = ('mount --bind "$UTAMP_PKG" "$UTAMP_PKG" && '
                  'mount -o remount,bind,ro "$UTAMP_PKG" && '
                  f'exec {sys.executable} -m utamp.cli plan --example gripper:3 --json')
        runs = [subprocess.run([*unshare, "sh", "-c", script], capture_output=True,
                               text=True, env=env, timeout=900, cwd=tmp_path)]
    out, err = quiet.communicate(timeout=900)
    assert quiet.returncode == 0 and err == "", err
    warm = subprocess.run(cmd, capture_output=True, text=True, env=env_quiet, timeout=600)
    assert warm.returncode == 0 and "compil" not in warm.stderr, warm.stderr
    assert json.loads(warm.stdout)["stats"]["jit_s"] < json.loads(out)["stats"]["jit_s"]
    if unshare is None:
        pytest.skip("UNTESTED: a read-only install caching kernels per user: no unshare with "
                    "mount namespaces here, so nothing can be mounted read-only")
    runs.append(subprocess.run([*unshare, "sh", "-c", script], capture_output=True,
                               text=True, env=env, timeout=900, cwd=tmp_path))
    for r in runs:
        assert r.returncode == 0, r.stderr
    cold, warm_s = (json.loads(r.stdout)["stats"]["jit_s"] for r in runs)
    first = runs[0].stderr.splitlines()[0]
    assert first.startswith("utamp: compiling the planner's kernels, once: ~20 s")
    assert first.endswith("no ahead-of-time build used: UTAMP_KERNELS=jit"), first
    assert str(home / ".cache" / "numba") in first               # where it says it caches
    assert "search kernels compiled:" in runs[0].stderr
    assert "compil" not in runs[1].stderr, runs[1].stderr
    assert warm_s < cold / 4, (cold, warm_s)
    assert not list((pkg / "utamp").rglob("*.nbi"))               # nothing in the package
    assert list((home / ".cache" / "numba").rglob("*.nbi"))


def test_the_notice_is_off_unless_enabled():
    jit_notice.disable()
    with jit_notice.watch("search"):
        pass                                # no numba import, nothing printed
    assert jit_notice._STATE["stream"] is None


def test_with_no_writable_install_nor_home_the_cache_goes_to_a_temporary_folder(
        tmp_path, monkeypatch, capsys):
    """The folder a read-only install used by a user without a writable home falls back
    to (numba would otherwise stop with "no locator available", exit 35)."""
    monkeypatch.setenv("NUMBA_CACHE_DIR", "")          # unset for it; restored after
    monkeypatch.setenv("XDG_CACHE_HOME", "/proc/utamp-no-home")     # takes no file
    real = jit_notice._writable                  # the install counts as read-only
    monkeypatch.setattr(jit_notice, "_writable", lambda folder: not str(folder).startswith(
        ("/proc", str(ROOT))) and real(folder))
    monkeypatch.setattr("tempfile.tempdir", str(tmp_path))
    got = jit_notice.ensure_cache_folder()
    assert got == str(tmp_path / f"utamp-numba-cache-{os.getuid()}")
    assert os.environ["NUMBA_CACHE_DIR"] == got
    err = capsys.readouterr().err
    assert "the compiled kernels are cached in" in err and got in err



def test_the_fallback_test_leaves_no_cache_folder_behind():
    """(It once left NUMBA_CACHE_DIR set for the tests after it: every subprocess after it
    compiled the kernels cold, 26 s for one plan.)"""
    assert os.environ.get("NUMBA_CACHE_DIR") == CACHE_AT_START
