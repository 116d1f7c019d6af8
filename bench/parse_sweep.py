"""Does utamp parse what Fast Downward parses? Every problem of the IPC collection.

    python3 bench/parse_sweep.py IPC_DIR [--out docs/parse-sweep.md]

utamp parses each domain and problem (FD's naming rules find the domain). A rejection for a
feature outside utamp's fragment (exit 34) is counted by feature; any other rejection
(exit 31) is then given to FD's translator: if FD accepts the task, utamp has a bug. The
report lists the counts and every such bug.
"""

from __future__ import annotations

import argparse
import re
import subprocess
import sys
import tempfile
from collections import Counter
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

from ipc_select import domain_file, natural, problems  # noqa: E402

from utamp.bench import contenders as C  # noqa: E402
from utamp.errors import PDDLError, UnsupportedFeature  # noqa: E402
from utamp.search.pddl import parse_domain, parse_problem  # noqa: E402


def fd_parses(domain: Path, problem: Path) -> bool:
    with tempfile.TemporaryDirectory() as tmp:
        try:
            out = C.run_group([sys.executable, C.fd_driver(), "--translate", str(domain),
                               str(problem)], 300, cwd=tmp)
        except subprocess.TimeoutExpired:
            return True  # it parsed: translating is what took the time
    return out.returncode == 0


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("ipc")
    ap.add_argument("--out", default=str(HERE.parent / "docs" / "parse-sweep.md"))
    args = ap.parse_args()
    root = Path(args.ipc)
    parsed, unsupported, bugs, fd_too = 0, Counter(), [], Counter()
    domains: dict[str, Counter] = {}
    cache: dict[Path, object] = {}
    for d in sorted((p for p in root.iterdir() if p.is_dir()), key=natural):
        for prob in problems(d):
            dom = domain_file(prob)
            if dom is None:
                continue
            row = domains.setdefault(d.name, Counter())
            try:
                if dom not in cache:
                    try:
                        cache[dom] = parse_domain(dom)
                    except (PDDLError, UnsupportedFeature) as exc:
                        cache[dom] = exc
                dm = cache[dom]
                if isinstance(dm, Exception):
                    raise dm
                parse_problem(prob, dm)
                parsed += 1
                row["parsed"] += 1
            except UnsupportedFeature as exc:
                feature = re.sub(r".*unsupported PDDL feature: ", "", str(exc))
                feature = re.sub(r"^requirement ", "", feature).split(" (")[0]
                unsupported[feature] += 1
                row["unsupported"] += 1
            except PDDLError as exc:
                if fd_parses(dom, prob):
                    bugs.append((f"{d.name}/{prob.name}", exc.format()))
                    row["bug"] += 1
                else:
                    fd_too[exc.format().split(": ", 1)[-1][:60]] += 1
                    row["both reject"] += 1
            print(f"{d.name}/{prob.name}: {dict(row)}", file=sys.stderr, flush=True)
    total = parsed + sum(unsupported.values()) + len(bugs) + sum(fd_too.values())
    lines = ["# Parsing the IPC collection", "",
             "Regenerate with `python3 bench/parse_sweep.py IPC_DIR` (a checkout of "
             "`aibasel/downward-benchmarks`).", "",
             f"- problems tried: {total:,} in {len(domains)} folders",
             f"- parsed by utamp: {parsed:,}",
             f"- outside utamp's fragment (exit 34, the feature named): "
             f"{sum(unsupported.values()):,}",
             f"- rejected by utamp although FD parses them (bugs): {len(bugs)}",
             f"- rejected by both: {sum(fd_too.values())}", "",
             "| feature outside the fragment | problems |", "|---|---|"]
    lines += [f"| {f} | {n:,} |" for f, n in unsupported.most_common()]
    if bugs:
        lines += ["", "## utamp rejects, FD parses", ""]
        lines += [f"- `{t}`: {msg}" for t, msg in bugs]
    lines += ["", "## Per folder", "", "| folder | parsed | outside the fragment | bugs |",
              "|---|---|---|---|"]
    lines += [f"| {d} | {c['parsed']} | {c['unsupported']} | {c['bug']} |"
              for d, c in domains.items()]
    Path(args.out).write_text("\n".join(lines) + "\n")
    print(f"wrote {args.out}", file=sys.stderr)


if __name__ == "__main__":
    main()
