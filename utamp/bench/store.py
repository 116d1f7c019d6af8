"""The sweep's results store: one SQLite row per (task, planner, repeat), written as each run
finishes, so an interrupted sweep resumes where it stopped. Plain SQLite (stdlib), readable
by pandas: ``pd.read_sql("select * from runs", sqlite3.connect(path))``."""

from __future__ import annotations

import json
import sqlite3
from collections.abc import Iterator
from pathlib import Path

from ..errors import PlanningError

SCHEMA = 1

COLUMNS = ("task", "planner", "repeat", "task_sha", "domain", "problem", "status", "wall_s",
           "cpu_s", "plan_length", "val", "lifted", "expanded", "timeout_s", "worker",
           "machine", "versions", "stats", "finished_at")

_CREATE = """
create table if not exists meta (key text primary key, value text not null);
create table if not exists runs (
    task text not null, planner text not null, repeat integer not null,
    task_sha text not null, domain text, problem text,
    status text not null, wall_s real, cpu_s real, plan_length integer,
    val integer, lifted integer, expanded integer, timeout_s real,
    worker text, machine text, versions text, stats text, finished_at text,
    primary key (task, planner, repeat));
"""


class StoreError(PlanningError):
    """A store that is not one, or one another utamp version wrote (exit 31)."""


class Store:
    """Opens (creating) the store at ``path``; ``version`` is this utamp's, which a store
    written by another version must match before runs are added to it."""

    def __init__(self, path: str | Path, version: str, *, writing: bool = True) -> None:
        self.path = str(path)
        if not writing and not Path(path).exists():
            raise StoreError("no such store", self.path)
        existed = Path(path).exists() and Path(path).stat().st_size > 0
        try:
            self.db = sqlite3.connect(self.path, timeout=30)
            if existed:                  # a file of another program is left as it was
                tables = {r[0] for r in self.db.execute(
                    "select name from sqlite_master where type = 'table'")}
                if not {"meta", "runs"} <= tables:
                    self.db.close()
                    raise StoreError("not a utamp results store (it has "
                                     f"{', '.join(sorted(tables)) or 'no'} tables); left as "
                                     "it was: give a new --store", self.path)
            if writing:
                self.db.executescript(_CREATE)
            meta = dict(self.db.execute("select key, value from meta").fetchall())
        except sqlite3.DatabaseError as exc:
            raise StoreError(f"not a utamp results store ({exc})", self.path) from None
        if writing and not meta:
            with self.db:
                self.db.executemany("insert into meta values (?, ?)",
                                    [("schema", str(SCHEMA)), ("utamp", version)])
            meta = {"schema": str(SCHEMA), "utamp": version}
        if meta.get("schema") != str(SCHEMA):
            raise StoreError(f"store schema {meta.get('schema')}, this utamp reads schema "
                             f"{SCHEMA}", self.path)
        self.version = meta.get("utamp", "?")
        if writing and self.version != version:
            raise StoreError(f"written by utamp {self.version}, this is utamp {version}: a "
                             "sweep must not mix versions; give a new --store", self.path)

    def done(self, retry: tuple[str, ...] = ()) -> dict[tuple[str, str, int], str]:
        """The finished runs: (task, planner, repeat) -> the task content's hash; runs whose
        status is in ``retry`` count as not run."""
        return {(t, p, r): sha for t, p, r, sha, status in
                self.db.execute("select task, planner, repeat, task_sha, status from runs")
                if status not in retry}

    def add(self, row: dict) -> None:
        """Write one finished run now (its own transaction)."""
        vals = [json.dumps(row[c]) if c in ("versions", "stats") else row.get(c)
                for c in COLUMNS]
        with self.db:
            self.db.execute(f"insert or replace into runs ({', '.join(COLUMNS)}) values "
                            f"({', '.join('?' * len(COLUMNS))})", vals)

    def rows(self) -> Iterator[dict]:
        """Every run; a row whose JSON columns do not parse comes with ``damaged`` naming
        them (and those columns empty), for the report to count and name, not to crash on."""
        cur = self.db.execute(f"select {', '.join(COLUMNS)} from runs order by rowid")
        for vals in cur:
            row = dict(zip(COLUMNS, vals, strict=True))
            bad = []
            for c in ("versions", "stats"):
                try:
                    row[c] = json.loads(row[c] or "{}")
                    if not isinstance(row[c], dict):
                        raise ValueError(c)
                except (ValueError, TypeError):
                    row[c] = {}
                    bad.append(c)
            if bad:
                row["damaged"] = ", ".join(bad)
            yield row

    def close(self) -> None:
        self.db.close()
