"""Planner-comparison sweeps: suites of tasks, contenders, a resumable SQLite store, runs on
Dask, and the report (``utamp bench run`` / ``utamp bench report``; docs/bench.md).

Needs ``pip install 'utamp[sweep]'`` (Dask distributed, tqdm, matplotlib, VAL); the other
contenders are optional: Fast Downward (``up-fast-downward``), pyperplan, pymimir.
"""
