"""Fuzzing the five input kinds of the ``utamp`` command: PDDL, SAS, plans, scenes, CLI args.

Each case is a real input mutated (bytes, tokens or lines, a few operations at a time, so
many mutants stay well-formed enough to reach grounding and search) or, for the command
line, an argument list drawn from the options and values a careless user types. The case
runs through ``utamp.cli.main`` in this process; :func:`judge` then holds the outcome to
the promises of docs/reliability.md:

- no exception leaves ``main`` and no traceback or internal error (exit 35) is printed;
- the exit code is a documented one for that command;
- an input error (31, 34) is one line naming the input file and the position
  (``file:line:col`` for PDDL, SAS and plans; ``file: key`` for scenes);
- a plan found is valid: utamp's lifted validator and VAL (PDDL, scenes), an independent
  replay of the operators (SAS); a plan ``validate`` accepts is accepted by VAL too.

``tests/test_fuzz.py`` runs a few hundred cases a kind in CI; ``bench/fuzz.py`` runs the
campaign (docs/reliability.md gives its command and counts).
"""

from __future__ import annotations

import contextlib
import gzip
import io
import os
import random
import re
import stat
import subprocess
from dataclasses import dataclass, field
from pathlib import Path

DATA = Path(__file__).parent / "data"
KINDS = ("pddl", "sas", "plan", "scene", "cli", "surface")
DOCUMENTED = {0, 1, 2, 11, 12, 22, 23, 31, 34}
ALLOWED = {"pddl": {0, 11, 12, 22, 23, 31, 34}, "sas": {0, 11, 12, 22, 23, 31, 34},
           "plan": {0, 1, 31, 34}, "scene": {0, 1, 11, 12, 22, 23, 31, 34},
           "cli": DOCUMENTED, "surface": DOCUMENTED | {40}}
LIMIT = "2"          # --time-limit of every planning case: the campaign must not stall

PDDL_TOKENS = ["(", ")", "()", ":action", ":parameters", ":precondition", ":effect", "and",
               "not", "or", "forall", "exists", "when", "either", "-", "?x", "?y", "object",
               ":types", ":constants", ":predicates", ":requirements", ":strips", ":typing",
               ":negative-preconditions", ":equality", "=", ":goal", ":init", ":objects",
               "define", "domain", "problem", ":domain", "imply", "0", "-1", "1e309",
               "99999999999999999999", "\x00", "\xe9", ";", "\n", "(and)", "(not)",
               "(increase (total-cost) 1)", ":action-costs", "?", "a-b", "_x", "(= ?x ?y)"]
NUMBERS = ["-1", "0", "1", "2", "3", "7", "255", "65535", "65536", "2147483647",
           "2147483648", "-2147483649", "9223372036854775808", "1e3", "x", ""]


@dataclass
class Seed:
    name: str
    domain: bytes
    problem: bytes
    plan: list[str] = field(default_factory=list)     # a valid plan, for plan mutants


@dataclass
class Case:
    kind: str
    argv: list[str]
    files: dict[str, bytes]                 # name in the work folder -> content
    note: str = ""                          # seed and mutation, for the report


@dataclass
class Outcome:
    case: Case
    code: int
    out: str
    err: str
    problem: str | None                     # what broke a promise; None: all kept
    judged_by_val: bool = False


# ---------------------------------------------------------------- seeds

def pddl_seeds() -> list[Seed]:
    from utamp.examples.classic import domain_text, example
    seeds = []
    for spec in ("blocksworld:4", "gripper:3", "logistics:2", "visitall:3"):
        d, p = example(spec)
        seeds.append(Seed(spec, d.encode(), p.encode()))
    for name in ("ferry", "rooms"):
        folder = DATA / "fdr" / name
        seeds.append(Seed(name, (folder / "domain.pddl").read_bytes(),
                          (folder / "problem.pddl").read_bytes()))
    ref = DATA / "reference"
    seeds.append(Seed("container_blocked", (ref / "reference-domain.pddl").read_bytes(),
                      (ref / "container_blocked.pddl").read_bytes()))
    del domain_text
    from utamp.search import solve
    for s in seeds:
        res = solve(s.domain.decode(), s.problem.decode(), time_limit=20)
        s.plan = res.plan if res.solved else []
    return seeds


def sas_seeds() -> list[tuple[str, bytes]]:
    out = []
    for f in sorted((DATA / "fd-sas").iterdir()):
        if f.suffix == ".sas" and f.stat().st_size < 60_000:
            out.append((f.stem, f.read_bytes()))
    for name in ("gripper-6", "ferry"):
        out.append((name, gzip.decompress((DATA / "fdr" / name / "output.sas.gz")
                                          .read_bytes())))
    return out


def scene_seeds() -> list[tuple[str, bytes]]:
    from utamp.scene import scene_path
    return [(n, Path(scene_path(n)).read_bytes())
            for n in ("stack", "mixed", "shelf", "green-blocks", "dinner-for-two", "hanoi",
                      "non-monotonic")]


@dataclass
class Seeds:
    pddl: list[Seed]
    sas: list[tuple[str, bytes]]
    scenes: list[tuple[str, bytes]]

    @classmethod
    def load(cls) -> Seeds:
        return cls(pddl_seeds(), sas_seeds(), scene_seeds())


# ---------------------------------------------------------------- mutation

_TOKEN = re.compile(rb"[()]|[^\s()]+")


def mutate_bytes(data: bytes, rng: random.Random, tokens: list[str], rounds: int = 0,
                 gentle: bool = False) -> bytes:
    """A few byte- and token-level edits of ``data``; ``gentle``: only a token swapped for
    another of the file or a number changed, so the mutant more often parses and reaches
    grounding, translation and search."""
    b = bytearray(data)
    for _ in range(rounds or rng.choice((1, 1, 1, 2, 3, 5))):
        op = rng.choice((2, 2, 8)) if gentle else rng.randrange(10)
        n = len(b)
        pos = rng.randrange(n + 1)
        if op == 0 and n:                               # delete a span
            del b[pos:pos + rng.randint(1, 16)]
        elif op == 1:                                   # insert a dictionary token
            b[pos:pos] = (" " + rng.choice(tokens) + " ").encode("utf-8", "surrogatepass")
        elif op in (2, 3):                              # replace a token by another
            toks = list(_TOKEN.finditer(bytes(b)))
            if toks:
                t = rng.choice(toks)
                new = (rng.choice(toks).group() if op == 2 else
                       rng.choice(tokens).encode("utf-8"))
                b[t.start():t.end()] = new
        elif op == 4 and n:                             # duplicate a span
            span = b[pos:pos + rng.randint(1, 64)]
            b[pos:pos] = span
        elif op == 5:                                   # raw bytes
            b[pos:pos] = bytes(rng.randrange(256) for _ in range(rng.randint(1, 4)))
        elif op == 6 and n:                             # truncate
            del b[rng.randrange(n):]
        elif op == 7:                                   # wrap a span in parentheses
            end = min(n, pos + rng.randint(0, 40))
            b[pos:end] = b"(" + b[pos:end] + b")"
        elif op == 8:                                   # a number made extreme
            nums = list(re.finditer(rb"-?\d+(\.\d+)?", bytes(b)))
            if nums:
                t = rng.choice(nums)
                b[t.start():t.end()] = rng.choice(NUMBERS).encode()
        else:                                           # swap two lines
            lines = bytes(b).split(b"\n")
            if len(lines) > 2:
                i, j = rng.randrange(len(lines)), rng.randrange(len(lines))
                lines[i], lines[j] = lines[j], lines[i]
                b = bytearray(b"\n".join(lines))
    return bytes(b)


def mutate_lines(data: bytes, rng: random.Random) -> bytes:
    """Line edits of a SAS file: numbers out of range, lines dropped or repeated."""
    lines = data.split(b"\n")
    for _ in range(rng.choice((1, 1, 2, 3))):
        i = rng.randrange(len(lines))
        op = rng.randrange(5)
        if op <= 1:
            words = lines[i].split(b" ")
            k = rng.randrange(len(words))
            words[k] = rng.choice(NUMBERS).encode()
            lines[i] = b" ".join(words)
        elif op == 2:
            del lines[i]
        elif op == 3:
            lines.insert(i, lines[rng.randrange(len(lines))])
        else:
            j = rng.randrange(len(lines))
            lines[i], lines[j] = lines[j], lines[i]
        if not lines:
            lines = [b""]
    return b"\n".join(lines)


def mutate_plan(plan: list[str], rng: random.Random, objects: list[str]) -> bytes:
    steps = list(plan)
    for _ in range(rng.choice((1, 1, 2, 3))):
        op = rng.randrange(7)
        i = rng.randrange(len(steps) + 1)
        if op == 0 and steps:
            del steps[min(i, len(steps) - 1)]
        elif op == 1 and steps:
            steps.insert(i, rng.choice(steps))
        elif op == 2 and len(steps) > 1:
            j = rng.randrange(len(steps))
            k = min(i, len(steps) - 1)
            steps[j], steps[k] = steps[k], steps[j]
        elif op == 3 and steps and objects:
            k = min(i, len(steps) - 1)
            words = steps[k].strip("()").split()
            if len(words) > 1:
                words[rng.randrange(1, len(words))] = rng.choice(objects)
                steps[k] = "(" + " ".join(words) + ")"
        elif op == 4:
            steps.insert(i, rng.choice(["; a comment", "", "0: (a)", "(", ")", "()",
                                        "(nosuch x)", "(a b) (c d)", "\t", "; \xe9"]))
        elif op == 5 and steps:
            del steps[i:]
        else:
            text = "\n".join(steps).encode()
            return mutate_bytes(text, rng, PDDL_TOKENS)
    return ("\n".join(steps) + "\n").encode()


# ---------------------------------------------------------------- cases

def make_case(kind: str, rng: random.Random, seeds: Seeds) -> Case:
    if kind == "pddl":
        s = rng.choice(seeds.pddl)
        which = rng.randrange(3)
        gentle = rng.random() < 0.5
        d = mutate_bytes(s.domain, rng, PDDL_TOKENS, gentle=gentle) if which != 1 else s.domain
        p = mutate_bytes(s.problem, rng, PDDL_TOKENS, gentle=gentle) if which != 0 else \
            s.problem
        enc = rng.choice(("fdr", "fdr", "strips"))
        return Case(kind, ["plan", "d.pddl", "p.pddl", "--quiet", "--time-limit", LIMIT,
                           "--encoding", enc, "--plan-file", "out.plan"],
                    {"d.pddl": d, "p.pddl": p}, f"{s.name} mutated {'dpb'[which]} {enc}")
    if kind == "sas":
        name, data = rng.choice(seeds.sas)
        m = mutate_lines(data, rng) if rng.random() < 0.7 else mutate_bytes(data, rng, NUMBERS)
        return Case(kind, ["plan", "--sas", "t.sas", "--quiet", "--time-limit", LIMIT,
                           "--plan-file", "out.plan"], {"t.sas": m}, name)
    if kind == "plan":
        s = rng.choice([x for x in seeds.pddl if x.plan])
        objects = sorted({w for step in s.plan for w in step.strip("()").split()[1:]})
        m = mutate_plan(s.plan, rng, objects + ["nosuch", "?x", "-"])
        return Case(kind, ["validate", "d.pddl", "p.pddl", "f.plan"],
                    {"d.pddl": s.domain, "p.pddl": s.problem, "f.plan": m}, s.name)
    if kind == "scene":
        name, data = rng.choice(seeds.scenes)
        m = mutate_bytes(data, rng, TOML_TOKENS, gentle=rng.random() < 0.5)
        verb = "simulate" if rng.random() < 0.1 else "solve"
        argv = [verb, "s.toml", "--quiet", "--time-limit", LIMIT]
        argv += ["--json", "out.json"]
        return Case(kind, argv, {"s.toml": m}, f"{name} {verb}")
    if kind == "cli":
        return _cli_case(rng, seeds)
    if kind == "surface":
        return _surface_case(rng, seeds)
    raise ValueError(kind)


# ---- the newer surfaces (issue 26): [robot] tables, output paths, bench run and report
# options, stores, NAME:SIZE families. Every case ends before any long work: a sweep's
# options always hold one bad value (a valid sweep starts a Dask cluster, seconds a case),
# scenes are exported (export-pddl) or solved with a time limit.

_ROBOT_VALUES = ['"panda"', '"none"', '"PANDA"', '""', '"ur5"', "1", "true", "[]",
                 '"panda "', '"../panda"', '"panda.toml"']
_RAILS = ["[-1.0, 1.0]", "[1.0, -1.0]", "[0, 0]", "[1e300, 1e300]", "[-1e309, 1]", "[nan, 1]",
          "[inf, inf]", "[1]", "[1, 2, 3]", "[\"a\", 1]", "[true, 1]", "1", "[]",
          "[-1000, 1000]", "[-1000.5, 0]", "[0, 2000]", "{a = 1}", "[[1], [2]]"]
_PATHS = ["out.json", "/proc/utamp-x.json", "/sys/utamp-x", "/", ".", "sub", "sub/",
          "missing/dir/out", "/dev/null", "/dev/full", "x" * 300, "a\x00b", "\xe9.json",
          "devnull", "sub/out.png", "", "-", "..", "nosuch/"]
# (not /dev/stdout: the campaign's workers answer on their stdout)
_FAMILIES = ["hanoi", "hanoi:3", "hanoi:0", "hanoi:13", "hanoi:", "hanoi:3:", "hanoi::1",
             "kitchen:2:5", "kitchen:2:-1", "kitchen:2:2147483648", "kitchen:", "kitchen:x",
             "sort-clutter:2", "sort-clutter:1e3", "blocks-world:4", "non-monotonic:1",
             "non-monotonic:99", "hanoi:3:1", ":3", "hanoi:+3", "hanoi: 3", "kitchen:02",
             "hanoi:3:0x1", "nosuch:3", "hanoi:3:1:2"]
_BENCH_BAD = [("--timeout", ["nan", "inf", "-inf", "0", "-1", "x", "1e400", ""]),
              ("--workers", ["0", "-1", "1000", "999999999999", "x", "1.5", ""]),
              ("--scheduler", ["", " ", "tcp://127.0.0.1:9", "nosuch://x", "tcp://", "::"]),
              ("--repeats", ["0", "-1", "x", ""]),
              ("--planners", ["", "nosuch", "utamp,", ",", "utamp,nosuch", "fd,fd"]),
              ("--store", ["foreign.sqlite", "sub", "/proc/x.sqlite", "junk.sqlite",
                           "missing/dir/s.sqlite"])]


def _surface_case(rng: random.Random, seeds: Seeds) -> Case:
    files = {"sub/": b"", "devnull@": b"/dev/null", "junk.sqlite": b"not a database " * 40,
             "foreign.sqlite": FOREIGN_SQLITE, "damaged.sqlite": DAMAGED_SQLITE,
             "suite.txt": b"d.pddl p.pddl\n", "d.pddl": seeds.pddl[0].domain,
             "p.pddl": seeds.pddl[0].problem}
    which = rng.random()
    if which < 0.3:                                  # a scene's [robot] table
        name, data = rng.choice(seeds.scenes[:3])
        text = data.decode()
        lines = ["[robot]"]
        if rng.random() < 0.8:
            lines.append(f"model = {rng.choice(_ROBOT_VALUES)}")
        if rng.random() < 0.7:
            lines.append(f"rail = {rng.choice(_RAILS)}")
        if rng.random() < 0.1:
            lines.append(f"{rng.choice(['speed', 'Model', 'rail '])} = 1")
        import re as _re
        text = _re.sub(r"\[robot\]\nmodel = \"none\"\n", "\n".join(lines) + "\n", text)
        if rng.random() < 0.5:
            text = text.replace("[task]\n", '[task]\nkin = "paper"\n', 1)
        files["s.toml"] = text.encode()
        verb = rng.choice(["export-pddl", "export-pddl", "solve"])
        argv = (["export-pddl", "s.toml", "-o", "exported"] if verb == "export-pddl" else
                ["solve", "s.toml", "--quiet", "--time-limit", LIMIT])
        return Case("surface", argv, files, f"[robot] {name} {verb}")
    if which < 0.55:                                 # output paths
        verb = rng.choice(["solve", "simulate", "export-pddl", "plan", "translate"])
        path = rng.choice(_PATHS)
        if verb == "export-pddl":
            argv = ["export-pddl", rng.choice(["stack", "hanoi:2"]), "-o", path]
        elif verb in ("plan", "translate"):
            opt = "--plan-file" if verb == "plan" else "-o"
            argv = [verb, "d.pddl", "p.pddl", opt, path, "--quiet"]
        else:
            opt = rng.choice(["--json", "--png", "--gif", "--glb"]) if verb == "simulate" \
                else "--json"
            argv = [verb, "stack", opt, path, "--quiet", "--time-limit", LIMIT]
        return Case("surface", argv, files, f"output {verb}")
    if which < 0.75:                                 # families
        argv = ["export-pddl", rng.choice(_FAMILIES), "-o", "exported"]
        return Case("surface", argv, files, "family")
    if which < 0.9:                                  # bench run, one value bad at least
        argv = ["bench", "run", "suite.txt", "--planners", "utamp", "--store", "s.sqlite"]
        for _ in range(rng.randint(1, 3)):
            opt, values = rng.choice(_BENCH_BAD)
            argv += [opt, rng.choice(values)]
        argv += ["--timeout", rng.choice(["nan", "0", "-1"])] if rng.random() < 0.3 else []
        if not _surely_bad(argv):
            argv += ["--repeats", "0"]
        return Case("surface", argv, files, "bench run")
    store = rng.choice(["damaged.sqlite", "foreign.sqlite", "junk.sqlite", "nosuch.sqlite",
                        "sub", "/proc/x.sqlite"])
    argv = ["bench", "report", store]
    if rng.random() < 0.5:
        argv += ["--reference", rng.choice(["utamp", "fd", "lama", "", "x" * 200])]
    if rng.random() < 0.4:
        argv += ["-o", rng.choice(_PATHS)]
    return Case("surface", argv, files, "bench report")


def _surely_bad(argv: list[str]) -> bool:
    """Does a ``bench run`` argv hold a value refused before any run starts?"""
    bad = {"--timeout": {"nan", "inf", "-inf", "0", "-1", "x", "1e400", ""},
           "--workers": {"0", "-1", "1000", "999999999999", "x", "1.5", ""},
           "--scheduler": {"", " ", "tcp://127.0.0.1:9", "nosuch://x", "tcp://", "::"},
           "--repeats": {"0", "-1", "x", ""},
           "--planners": {"", "nosuch", ",", "utamp,nosuch"},
           "--store": {"foreign.sqlite", "sub", "/proc/x.sqlite", "junk.sqlite",
                       "missing/dir/s.sqlite"}}
    return any(a in bad and b in bad[a] for a, b in zip(argv, argv[1:], strict=False))


def _sqlite_bytes(build) -> bytes:
    import sqlite3
    import tempfile as _tf
    with _tf.TemporaryDirectory() as d:
        path = Path(d) / "s.sqlite"
        db = sqlite3.connect(path)
        build(db)
        db.commit()
        db.close()
        return path.read_bytes()


FOREIGN_SQLITE = _sqlite_bytes(lambda db: db.execute("create table notes (x)"))


def _damaged(db) -> None:
    from utamp.bench.store import _CREATE, COLUMNS
    db.executescript(_CREATE)
    db.executemany("insert into meta values (?, ?)", [("schema", "1"), ("utamp", "0.1.0")])
    row = dict(task="t", planner="utamp", repeat=0, task_sha="x", status="solved",
               wall_s=1.0, versions="{bad", stats="[1, 2]")
    db.execute(f"insert into runs ({', '.join(COLUMNS)}) values "
               f"({', '.join('?' * len(COLUMNS))})", [row.get(c) for c in COLUMNS])


DAMAGED_SQLITE = _sqlite_bytes(_damaged)


TOML_TOKENS = ["[scene]", "[task]", "[[boxes]]", "[[tables]]", "=", "\"\"", "[]", "{}", "1",
               "-1", "0.0", "1e308", "1e309", "nan", "inf", "true", "\"a b\"", "\"(x)\"",
               "name", "size", "position", "rpy", "goal", "mode", "\n", "#", "\"\\u00e9\"",
               "[1, 2]", "[[1]]", "{a = 1}", "'''", "\"on\"", "\"in\"", "9999"]

_VERBS = ["plan", "translate", "validate", "solve", "simulate", "demo", "export-pddl",
          "bogus", "", "-h"]
_OPTIONS = ["--time-limit", "--memory-limit", "--plan-file", "--json", "--example", "--sas",
            "--heuristic", "--encoding", "--no-preferred", "--quiet", "-o", "--png", "--glb",
            "--disturb", "--seed", "--replan-limit", "--", "-x", "--time-limit=1"]
_VALUES = ["nan", "inf", "-1", "0", "1e400", "0.5", "3", "1", "-", "", "\xe9", "x" * 300,
           "missing/dir/out", "d.pddl", "p.pddl", "t.sas", "s.toml", ".", "..", "sub",
           "out.plan", "blocksworld:3", "gripper:0", "visitall:2:5", "logistics:-2",
           "blocksworld:x", "nosuch", "ff", "add", "blind", "strips", "fdr", "stack",
           "green-blocks", "mixed", "devnull", "gripper:10001", "1e-9", "0x10",
           "hanoi:3", "kitchen:0", "agnostic", "--method"]


def _cli_case(rng: random.Random, seeds: Seeds) -> Case:
    s = rng.choice(seeds.pddl[:4])
    argv = [rng.choice(_VERBS)]
    for _ in range(rng.randint(0, 6)):
        if rng.random() < 0.55:
            argv.append(rng.choice(_OPTIONS))
        argv.append(rng.choice(_VALUES))
    argv = [a for a in argv if a != ""] if rng.random() < 0.5 else argv
    if argv and argv[0] in ("plan", "translate", "solve", "simulate", "demo") and \
            "--time-limit" not in argv and not any(a.startswith("--time-limit=") for a in argv):
        argv += ["--time-limit", LIMIT]       # the campaign must not stall
    files = {"d.pddl": s.domain, "p.pddl": s.problem, "sub/": b"", "devnull@": b"/dev/null",
             "t.sas": seeds.sas[0][1], "s.toml": seeds.scenes[0][1]}
    return Case("cli", argv, files, "argv")


# ---------------------------------------------------------------- running and judging

def write_files(case: Case, folder: Path) -> None:
    for name, data in case.files.items():
        if name.endswith("/"):
            (folder / name).mkdir(exist_ok=True)
        elif name.endswith("@"):                 # a symbolic link to a device
            link = folder / name[:-1]
            if not link.is_symlink():
                link.symlink_to(data.decode())
        else:
            (folder / name).write_bytes(data)


def run_case(case: Case, folder: Path, val: str | None) -> Outcome:
    """Run ``case`` in ``folder`` (the working directory while it runs) and judge it."""
    from utamp.cli import main
    write_files(case, folder)
    out, err = io.StringIO(), io.StringIO()
    here = os.getcwd()
    os.chdir(folder)
    try:
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            try:
                code = main(list(case.argv))
            except SystemExit as exc:           # argparse's own exits: an int code
                code = exc.code if isinstance(exc.code, int) else -1
            except BaseException as exc:        # noqa: BLE001 - exactly what we look for
                code = -2
                err.write(f"\nESCAPED {type(exc).__name__}: {exc}\nTraceback (escaped)\n")
    finally:
        os.chdir(here)
    o = Outcome(case, code, out.getvalue(), err.getvalue(), None)
    o.problem = judge(o, folder, val)
    if not stat.S_ISCHR(os.stat("/dev/null").st_mode):
        o.problem = "/dev/null is no longer a device"     # an output removed it (once did)
    return o


_POS = re.compile(r":(\d+):(\d+): ")


def judge(o: Outcome, folder: Path, val: str | None) -> str | None:
    """What promise the outcome broke, or None."""
    c, kind = o.case, o.case.kind
    if o.code == -2 or "Traceback" in o.err:
        return "traceback"
    if o.code == 35 or "internal error" in o.err:
        return "internal error"
    if o.code not in ALLOWED[kind]:
        return f"exit {o.code} not documented for {kind}"
    if kind == "cli":
        return None
    if kind == "surface":
        return _check_surface(o, folder)
    if o.code in (31, 34):
        # warnings (a requirement not declared, as FD warns) may come first
        lines = [x for x in o.err.splitlines() if x.strip() and ": warning: " not in x]
        if len(lines) != 1:
            return f"{len(lines)} lines for one input error"
        msg = lines[0]
        names = [n for n in c.files if not n.endswith(("/", "@"))]
        if kind == "scene":
            if not re.match(r"utamp: error: s\.toml: ", msg):
                return "scene error not naming the file"
            return None
        if not any(f"{n}:" in msg for n in names):
            return "input error not naming the file"
        if ": cannot read " in msg:
            return None       # the file as a whole (missing, a folder, not gzip): no position
        m = _POS.search(msg)
        if not m or int(m.group(1)) < 1 or int(m.group(2)) < 1:
            return "input error without line:col"
        return None
    if o.code == 0 and kind == "pddl":
        return _check_pddl_plan(o, folder, val)
    if o.code == 0 and kind == "sas":
        return _check_sas_plan(folder)
    if kind == "plan":
        return _check_validate(o, folder, val)
    if o.code == 0 and kind == "scene":
        return _check_scene_plan(o, folder, val)
    return None


def _check_surface(o: Outcome, folder: Path) -> str | None:
    """The newer surfaces' promises: a refusal is one line saying ``utamp`` and what, a
    foreign store is left byte for byte, nothing is half-written."""
    quiet_status = "--quiet" in o.case.argv and o.code in (11, 12, 22, 23)  # by code alone
    if o.code != 0 and not quiet_status:
        lines = [x for x in o.err.splitlines() if x.strip() and not x.startswith(
            ("executing:", "usage:", " ", "utamp bench: ", "drawing "))]
        if not lines or not lines[-1].startswith("utamp"):
            return f"exit {o.code} without a one-line reason"
    if (folder / "foreign.sqlite").read_bytes() != FOREIGN_SQLITE:
        return "a foreign SQLite file was changed"
    if list(folder.rglob(".*.tmp")):
        return "a temporary file was left"
    return None


def _plan_lines(path: Path) -> list[str]:
    return [x for x in path.read_text().splitlines() if x.strip() and not x.startswith(";")]


def _lifted_valid(d: Path, p: Path, plan) -> bool:
    from utamp.search.pddl import load
    from utamp.search.validate import validate_plan
    dom, prob = load(d, p)
    return validate_plan(dom, prob, plan).valid


def run_val(val: str, d: Path, p: Path, plan: Path) -> bool | None:
    """VAL's verdict: True valid, False invalid, None when VAL cannot read the task."""
    r = subprocess.run([val, d, p, plan], capture_output=True, text=True, timeout=60,
                       env={**os.environ, "LC_ALL": "C"}, errors="replace")
    if "Plan valid" in r.stdout:
        return True
    if "Plan failed" in r.stdout or "Goal not satisfied" in r.stdout or \
            "Plan invalid" in r.stdout:
        return False
    return None


def _check_pddl_plan(o: Outcome, folder: Path, val: str | None) -> str | None:
    d, p, plan = folder / "d.pddl", folder / "p.pddl", folder / "out.plan"
    if not plan.exists():
        return "exit 0 without a plan file"
    if not _lifted_valid(d, p, _plan_lines(plan)):
        return "plan refused by the lifted validator"
    if val:
        verdict = run_val(val, d, p, plan)
        o.judged_by_val = verdict is not None
        if verdict is False:
            return "plan refused by VAL"
    return None


def _check_validate(o: Outcome, folder: Path, val: str | None) -> str | None:
    if not val or o.code not in (0, 1):
        return None
    verdict = run_val(val, folder / "d.pddl", folder / "p.pddl", folder / "f.plan")
    o.judged_by_val = verdict is not None
    if o.code == 0 and verdict is False:
        return "validate accepted a plan VAL refuses"
    return None


def _check_scene_plan(o: Outcome, folder: Path, val: str | None) -> str | None:
    import json

    from utamp.execution.problem import utamp_task
    from utamp.scene import load_scene
    rep = folder / "out.json"
    if not rep.exists():
        return "exit 0 without the --json file"
    obj = json.loads(rep.read_text())
    if "plan" not in obj:
        return None          # a simulate report: the simulator's own checks judged it
    plan = obj["plan"]
    task = utamp_task(load_scene(folder / "s.toml"))
    (folder / "sd.pddl").write_text(task.domain)
    (folder / "sp.pddl").write_text(task.problem)
    (folder / "s.plan").write_text("\n".join(plan) + "\n")
    if not _lifted_valid(folder / "sd.pddl", folder / "sp.pddl", plan):
        return "scene plan refused by the lifted validator"
    if val:
        verdict = run_val(val, folder / "sd.pddl", folder / "sp.pddl", folder / "s.plan")
        o.judged_by_val = verdict is not None
        if verdict is False:
            return "scene plan refused by VAL"
    return None


# ---------------------------------------------------------------- an independent SAS replay

def _check_sas_plan(folder: Path) -> str | None:
    plan = folder / "out.plan"
    if not plan.exists():
        return "exit 0 without a plan file"
    try:
        task = read_sas_plainly((folder / "t.sas").read_text())
    except (ValueError, IndexError, UnicodeDecodeError) as exc:
        return f"utamp planned for a SAS file a plain reading refuses ({exc})"
    return replay_sas(task, _plan_lines(plan))


def read_sas_plainly(text: str) -> dict:
    """A straightforward reading of FD's SAS format (version 3), written apart from
    utamp's reader so the two can disagree."""
    lines = [x.strip() for x in text.split("\n")]
    i = 0

    def take(expected: str | None = None) -> str:
        nonlocal i
        line = lines[i]
        i += 1
        if expected is not None and line != expected:
            raise ValueError(f"line {i}: expected {expected}, found {line!r}")
        return line

    take("begin_version"), take("3"), take("end_version")
    take("begin_metric"), take(), take("end_metric")
    ranges = []
    for _ in range(int(take())):
        take("begin_variable"), take(), take()
        r = int(take())
        for _ in range(r):
            take()
        take("end_variable")
        ranges.append(r)
    for _ in range(int(take())):
        take("begin_mutex_group")
        for _ in range(int(take())):
            take()
        take("end_mutex_group")
    take("begin_state")
    init = [int(take()) for _ in ranges]
    take("end_state")
    take("begin_goal")
    goal = [tuple(map(int, take().split())) for _ in range(int(take()))]
    take("end_goal")
    ops = {}
    for _ in range(int(take())):
        take("begin_operator")
        name = take()
        prevail = [tuple(map(int, take().split())) for _ in range(int(take()))]
        effects = []
        for _ in range(int(take())):
            nums = list(map(int, take().split()))
            nc = nums[0]
            conds = [(nums[1 + 2 * k], nums[2 + 2 * k]) for k in range(nc)]
            var, pre, post = nums[1 + 2 * nc:4 + 2 * nc]
            effects.append((conds, var, pre, post))
        take()                                   # cost
        take("end_operator")
        ops.setdefault("(" + name + ")", []).append((prevail, effects))
    for v, x in [*goal, *(p for alts in ops.values() for pv, _ in alts for p in pv)]:
        if not (0 <= v < len(ranges) and 0 <= x < ranges[v]):
            raise ValueError(f"fact {v}={x} out of range")
    return {"ranges": ranges, "init": init, "goal": goal, "ops": ops}


def replay_sas(task: dict, plan: list[str]) -> str | None:
    state = list(task["init"])
    ops = {" ".join(k.split()): v for k, v in task["ops"].items()}
    for n, step in enumerate(plan, 1):
        key = " ".join(step.split())
        if key not in ops:
            return f"SAS plan step {n} {step!r} names no operator"
        # a plan names operators: of several with one name, any applicable one will do
        fits = [(pv, ef) for pv, ef in ops[key]
                if all(state[v] == x for v, x in pv) and
                all(pre == -1 or state[v] == pre for _, v, pre, _ in ef)]
        if not fits:
            return f"SAS plan step {n} {step!r} is not applicable"
        prevail, effects = fits[0]
        fire = [(v, post) for conds, v, _, post in effects
                if all(state[cv] == cx for cv, cx in conds)]
        for v, post in fire:
            state[v] = post
    if any(state[v] != x for v, x in task["goal"]):
        return "SAS plan does not reach the goal"
    return None
