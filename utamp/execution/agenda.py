"""A scene goal in stages for the goal agenda (utamp.search.agenda): ``[task] agenda``.

``"towers"`` (the default): the items of a tower bottom up, each ``A on B`` after the one
that puts B on something, the rest of the goal with the top; shorter plans on towers, the
same search elsewhere. ``"items"``: one stage per object the goal names (tower items bottom
up, then in the goal's order): on large tables a search of minutes becomes one of seconds,
for longer plans, since each stage is met without regard to the next
(docs/search.md measures both). ``"none"``: the whole goal at once.
"""

from __future__ import annotations

from ..domains import vocabulary as V

AGENDAS = V.AGENDAS


def _towers(goal_atoms) -> tuple[dict[str, int], dict[str, str]]:
    """Each stacked object's level in its tower (1: on a box not stacked by the goal) and
    each of its atoms' object."""
    under = {}
    for a in goal_atoms:
        f = V.Fact.parse(a)
        if f.pred == V.resting_on("?", "?").pred:
            under[f.args[0]] = f.args[1]

    def depth(o: str, seen: tuple = ()) -> int:
        b = under.get(o)
        return 1 if b not in under or b in seen else 1 + depth(b, (*seen, o))

    item = {str(x): o for o, b in under.items()
            for x in (*V.rests_on(o, b), V.resting_on(o, b))}
    return {o: depth(o) for o in under}, item


def _subject(atom: str, item: dict[str, str]) -> str | None:
    """The object a goal atom is about (None: the hand)."""
    if atom in item:
        return item[atom]
    f = V.Fact.parse(atom)
    if f.pred == _OC and f.args[0] == V.IN and f.args[1] != V.HAND:
        return f.args[2]                          # (oc in S A): A in S
    if f.pred in (_ON_TABLE, *V.PROCESS_GOALS):
        return f.args[0]
    return None


_OC, _ON_TABLE = V.inside("?", "?").pred, V.on_table("?", "?").pred


def goal_stages(goal_atoms, agenda: str = "towers") -> list[list[str]] | None:
    """``goal_atoms`` in stages by ``agenda`` (the module's docstring); None for one stage."""
    if agenda not in AGENDAS:
        raise ValueError(f"unknown agenda {agenda!r}; choose from {', '.join(AGENDAS)}")
    if agenda == "none":
        return None
    level, item = _towers(goal_atoms)
    if agenda == "towers":
        last = max(level.values(), default=1)
        if last < 2:
            return None
        stages: list[list[str]] = [[] for _ in range(last)]
        for a in goal_atoms:
            stages[level[item[a]] - 1 if a in item else last - 1].append(a)
        return stages
    by: dict[str, list[str]] = {}
    rest: list[str] = []
    for a in goal_atoms:
        s = _subject(a, item)
        (rest if s is None else by.setdefault(s, [])).append(a)
    first = list(by)
    order = sorted(by, key=lambda o: (o not in level, level.get(o, 0), first.index(o)))
    stages = [by[o] for o in order]
    if not stages:
        return None
    stages[-1] += rest
    return stages if len(stages) > 1 else None


__all__ = ["AGENDAS", "goal_stages"]
