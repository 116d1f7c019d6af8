"""Numbers a user gives on the newer surfaces are checked where they enter (issue 26):
one line naming the option or key, the documented exit code, nothing run."""

from __future__ import annotations

from pathlib import Path

import pytest

from utamp.cli import main

ROOT = Path(__file__).resolve().parent.parent
SUITE = str(ROOT / "bench" / "suites" / "reference.txt")


@pytest.mark.parametrize("argv, code, says", [
    (["simulate", "stack", "--seed", "-1"], 2, "argument --seed: expected 0 to 2^31 - 1"),
    (["simulate", "stack", "--seed", "2147483648"], 2, "expected 0 to 2^31 - 1"),
    (["solve", "kitchen:"], 31, "write kitchen, kitchen:SIZE or kitchen:SIZE:SEED"),
    (["solve", "kitchen:2:"], 31, "not 'kitchen:2:'"),
    (["bench", "run", SUITE, "--timeout", "nan"], 2, "--timeout must be a positive, finite"),
    (["bench", "run", SUITE, "--timeout", "inf"], 2, "--timeout must be a positive, finite"),
    (["bench", "run", SUITE, "--scheduler", ""], 2, "--scheduler needs an address"),
    (["bench", "run", SUITE, "--workers", "1000"], 2, "--workers must be from 1 to"),
])
def test_a_bad_number_is_one_line_and_runs_nothing(argv, code, says, capsys, tmp_path,
                                                   monkeypatch):
    monkeypatch.chdir(tmp_path)
    try:
        got = main([*argv, "--quiet"] if argv[0] != "bench" else argv)
    except SystemExit as exc:       # argparse's own usage errors end the call so
        got = exc.code
    assert got == code
    err = capsys.readouterr().err.strip()
    assert says in err and "Traceback" not in err, err
    assert err.splitlines()[-1].count("error") == 1 and says in err.splitlines()[-1]
    assert not list(tmp_path.iterdir())              # no store, no output written


@pytest.mark.parametrize("rail", ["[1e300, 1e300]", "[-2000.0, 0.0]", "[0.0, 1001.0]"])
def test_a_rail_beyond_the_documented_range_is_refused(rail, tmp_path, capsys):
    path = tmp_path / "s.toml"
    path.write_text((ROOT / "utamp" / "scene" / "scenes" / "stack.toml").read_text()
                    .replace('[robot]\nmodel = "none"', f'[robot]\nmodel = "none"\nrail = {rail}'))
    assert main(["solve", str(path), "--quiet"]) == 31
    assert "robot.rail: expected low <= high, each within ±1000 m" in capsys.readouterr().err


@pytest.mark.parametrize("argv", [["solve", "stack", "--json", "/proc/utamp-nope.json"],
                                  ["simulate", "stack", "--png", "/proc/utamp-nope.png"],
                                  ["export-pddl", "stack", "-o", "/proc/utamp-nope"]])
def test_an_output_place_that_takes_no_file_is_said_before_any_work(argv, capsys):
    """/proc takes no new file, whoever asks (root too): exit 2 naming the option, before
    any planning (nothing on stdout)."""
    got = main([*argv, "--quiet"] if argv[0] != "export-pddl" else argv)
    out = capsys.readouterr()
    assert got == 2 and out.out == "", out
    assert out.err.startswith(f"utamp {argv[0]}: {argv[2]} ") and "cannot" in out.err


def test_a_full_device_is_exit_31_in_one_line(capsys):
    if not Path("/dev/full").exists():
        pytest.skip("UNTESTED: a write that fails half-way: there is no /dev/full here")
    assert main(["solve", "stack", "--quiet", "--json", "/dev/full"]) == 31
    err = capsys.readouterr().err.strip()
    assert err == "utamp: error: /dev/full: could not write it: No space left on device"


def test_utamp_alone_prints_its_help_and_version_says_it(capsys):
    assert main([]) == 2
    err = capsys.readouterr().err
    assert err.startswith("usage: utamp") and "simulate" in err and "export-pddl" in err
    with pytest.raises(SystemExit) as exc:
        main(["--version"])
    assert exc.value.code == 0
    from utamp import __version__
    assert capsys.readouterr().out.strip() == f"utamp {__version__}"
