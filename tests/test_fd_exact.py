"""utamp's search on Fast Downward's own translations expands exactly the states FD does.

The SAS files were written by FD's translator and the expected counts by FD's search
(``expected.json``); this pins utamp's search semantics to FD's without needing FD here.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from utamp.cli import main
from utamp.errors import PDDLError
from utamp.examples import classic
from utamp.search.lazy_search import lazy_gbfs
from utamp.search.sas import read_sas

from .conftest import REFERENCE, assert_plan_valid

DIR = Path(__file__).parent / "data" / "fd-sas"
EXPECTED = {k: v for k, v in json.loads((DIR / "expected.json").read_text()).items()
            if not k.startswith("_")}


# the PDDL each SAS file was translated from (the generators are deterministic)
SOURCES = {
    "logistics-12": ("logistics", lambda: classic.logistics(4, 2, 12, 2, 3)),
    "blocksworld-14": ("blocksworld", lambda: classic.blocksworld(14, 1)),
    "visitall-7": ("visitall", lambda: classic.visitall(7, 7, 2, 0.1, 4)),
    "gripper-20": ("gripper", lambda: classic.gripper(20)),
}


def _pddl(name: str):
    if name in SOURCES:
        dom, gen = SOURCES[name]
        return classic.domain_text(dom), gen()
    return REFERENCE / "reference-domain.pddl", REFERENCE / f"{name}.pddl"


def _file(name: str) -> Path:
    plain = DIR / f"{name}.sas"
    return plain if plain.exists() else DIR / f"{name}.sas.gz"


@pytest.mark.parametrize("name", sorted(EXPECTED))
def test_same_expansions_as_fast_downward(tmp_path, name):
    task = read_sas(_file(name))
    res = lazy_gbfs(task)
    assert res.status == "solved"
    exp = EXPECTED[name]
    assert (res.stats["expanded"], res.stats["evaluated"], len(res.plan)) == (
        exp["expanded"], exp["evaluated"], exp["plan_length"])
    # the plan, in PDDL action names, is valid for the task FD translated
    assert_plan_valid(tmp_path, *_pddl(name), [task.op_name(o) for o in res.plan])


def test_plan_replays_on_the_sas_task():
    """The plan found on a SAS task is applicable step by step and reaches the goal."""
    task = read_sas(_file("logistics-12"))
    res = lazy_gbfs(task)
    state = set(task.init.tolist())
    for o in res.plan:
        pre = task.pre_idx[task.pre_ptr[o]:task.pre_ptr[o + 1]]
        assert set(pre.tolist()) <= state
        state -= set(task.del_idx[task.del_ptr[o]:task.del_ptr[o + 1]].tolist())
        state |= set(task.add_idx[task.add_ptr[o]:task.add_ptr[o + 1]].tolist())
    assert set(task.goal.tolist()) <= state


def test_cli_plans_sas_files(tmp_path, capsys):
    assert main(["plan", "--sas", str(_file("gripper-20")), "--quiet"]) == 0
    out = capsys.readouterr().out.strip().splitlines()
    assert len(out) == 78 and out[0].startswith("(") and out[-1].startswith("; cost = 77")
    assert_plan_valid(tmp_path, *_pddl("gripper-20"), out[:-1])


def test_malformed_sas_is_an_input_error(tmp_path):
    bad = tmp_path / "bad.sas"
    bad.write_text("begin_version\n3\nend_version\nbegin_metric\nzero\n")
    with pytest.raises(PDDLError) as err:
        read_sas(bad)
    assert err.value.exit_code == 31 and "bad.sas" in str(err.value)
