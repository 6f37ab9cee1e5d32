#!/usr/bin/python3
"""Fuzz test of the scene, particle-CSV and snapshot readers through the CLI (issue 10, item 3).

Mutates the valid scenes of configs/scenes, a valid particle CSV (and its scene) and a valid result
file used as a snapshot source: deleted, duplicated, renamed and retyped keys, huge, negative,
NaN/inf values, empty files, binary garbage, deep nesting, wrong types, truncated files. Every case
runs `mhdem check` (and a sample `mhdem run` with every stage capped at a few hundred steps) under a
per-case timeout and must end with
  - exit 2 and exactly one non-empty line 'mhdem: ...' on stderr for a mutation that is invalid by
    construction (unknown or duplicated key, wrong type, NaN/inf number, garbage, empty file, ...);
  - exit 0 ('ok: ...' on stdout) or exit 2 (one line) for one that may stay valid (a deleted key
    that has a default, a negative or huge number, a truncated file);
  - for `run` also exit 3 (a stage that hit its step cap), never a signal, never exit 1, never a
    timeout.
Deterministic: the case list is a function of --seed. A failing case is printed with its seed,
index, mutation and the path of its files (kept in WORKDIR/fail_<index>/).

usage: fuzz_inputs.py MHDEM SCENES_DIR WORKDIR [--seed S] [--cases N] [--jobs J] [--run-every K]
                      [--timeout T] [--only INDEX]
"""
import argparse
import copy
import math
import os
import random
import re
import shutil
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor

import yaml

MUST_FAIL, MAY_PASS = "invalid", "maybe-valid"

# ---------------------------------------------------------------------------------------------
# Base inputs

CSV_TEXT = """# a small loose packing of 40 disks (metres)
x, y, r, vx, vy, omega
"""


def make_csv_rows(rng):
    rows = []
    for j in range(5):
        for i in range(8):
            rows.append((0.006 + 0.0095 * i, 0.006 + 0.0095 * j, 0.004 + 0.0005 * ((i + j) % 3),
                         0.01 * ((i % 3) - 1), 0.0, 0.0))
    return rows


def csv_base_text(rng):
    return CSV_TEXT + "".join(f"{x!r}, {y!r}, {r!r}, {vx!r}, {vy!r}, {w!r}\n"
                              for x, y, r, vx, vy, w in make_csv_rows(rng))


CSV_SCENE = """name: fuzz_csv
seed: 3
materials:
  particle: {density: 2650, kn: 6.0e8, ks: 4.0e8, kn_over_kun: 0.95, friction: 0.5, rolling_beta: 0.5}
  wall: {kn: 6.0e8, ks: 4.0e8, friction: 0.0}
damping: {restitution: 0.5, calibration: exact}
particles: {source: csv, file: packing.csv}
walls: {x_min: 0.0, x_max: 0.1, y_min: 0.0, y_max: 0.07}
effects: [contacts, rolling_resistance, viscous_damping, pore_fluid]
fluid: {mode: grid, pressure: 1.0e7, grid: {cells: {x: 4, y: 3}}}
time_step: {mode: auto, safety: 0.2}
stages:
  - name: squeeze
    kind: move_walls
    wall_velocity: {left: 0.1, right: -0.1, bottom: 0.1, top: -0.1}
    local_damping: 0.7
    end: {duration: 1.0e-4}
    max_steps: 200000
  - {name: hold, kind: hold, stress: 1.0e5, end: {duration: 1.0e-4}}
outputs: {series_every: 10, snapshot_every: 50}
"""

SNAPSHOT_SCENE = """name: fuzz_snapshot
particles: {source: snapshot, file: base.h5, snapshot: -1}
walls: {x_min: 0.0, x_max: 0.1, y_min: 0.0, y_max: 0.07}
effects: [contacts, rolling_resistance, viscous_damping, bonds]
neighbour: {skin: 3.0e-3}
mh: {temperature: 283.0, strength: {form: linear, linear: {q_ref: 1.5e7}}, rate: {sign_fix: true, min_rate: 1.0}}
stages:
  - {name: activate, kind: activate_bonds, bonding: {saturation: 0.25, min_thickness_floor: 5.0e-4, max_gap: 1.0e-3}}
  - {name: settle, kind: relax, end: {duration: 1.0e-4, unbalanced_force_ratio: 1.0e-3}}
"""


# ---------------------------------------------------------------------------------------------
# Tree helpers

def leaves(tree, path=()):
    """(path, value) of every scalar leaf and every container of a YAML tree."""
    out = [(path, tree)]
    if isinstance(tree, dict):
        for k, v in tree.items():
            out += leaves(v, path + (k,))
    elif isinstance(tree, list):
        for k, v in enumerate(tree):
            out += leaves(v, path + (k,))
    return out


def get(tree, path):
    for p in path:
        tree = tree[p]
    return tree


def put(tree, path, value):
    get(tree, path[:-1])[path[-1]] = value


def is_number(v):
    return isinstance(v, (int, float)) and not isinstance(v, bool)


# A scalar written raw into the YAML text (`.nan`, `0x10`, `[[[1]]]`): the tree holds a placeholder
# token that dump() replaces by the raw text after PyYAML has emitted the rest.
class Raw(str):
    pass


def dump(tree):
    raws = []

    def swap(v):
        if isinstance(v, Raw):
            raws.append(str(v))
            return f"RAWTOKEN{len(raws) - 1}X"
        if isinstance(v, dict):
            return {k: swap(w) for k, w in v.items()}
        if isinstance(v, list):
            return [swap(w) for w in v]
        return v

    text = yaml.safe_dump(swap(tree), default_flow_style=None, sort_keys=False, width=100)
    return re.sub(r"RAWTOKEN(\d+)X", lambda m: raws[int(m.group(1))], text)


# ---------------------------------------------------------------------------------------------
# Mutations of a scene tree: each returns (kind, description, verdict, text) or None

NAN_INF = [".nan", ".NaN", ".inf", "-.inf", "nan", "inf", "1e400", "-1e400", "NaN"]
HUGE = ["1e300", "9223372036854775807", "9223372036854775808", "18446744073709551616",
        "1" + "0" * 40, "1e308", "10000000", "10000001", "2147483648"]
NEGATIVE = ["-1", "-0.0", "-1e-300", "-1e300", "0", "-5"]
WRONG = ["abc", "'0.5'", "\"1\"", "0x10", "yes", "on", "~", "null", "[1, 2]", "{a: 1}", "true",
         "1_000", "1,5", "0o17", "+-1", ".", "1e", "e5", "--1", "1.2.3", "!!binary AAAA",
         "*a", "''", "\"\\0\""]


def deep(depth, kind):
    if kind == 0:
        return "[" * depth + "1" + "]" * depth
    return "{a: " * depth + "1" + "}" * depth


def mutate_tree(rng, tree, is_csv_scene):
    t = copy.deepcopy(tree)
    items = [(p, v) for p, v in leaves(t) if p]
    scalars = [(p, v) for p, v in items if not isinstance(v, (dict, list))]
    numbers = [(p, v) for p, v in scalars if is_number(v)]
    mappings = [(p, v) for p, v in leaves(t) if isinstance(v, dict)]
    keyed = [(p, v) for p, v in items if isinstance(p[-1], str)]
    op = rng.choice(["delete", "delete", "rename", "unknown", "retype", "retype", "nan", "nan",
                     "huge", "negative", "deep", "container", "swap", "list_item", "stage_kind",
                     "duplicate"])
    if op == "delete":
        p, _ = rng.choice(keyed)
        del get(t, p[:-1])[p[-1]]
        return op, f"delete {fmt(p)}", MAY_PASS, dump(t)
    if op == "rename":
        p, v = rng.choice(keyed)
        parent = get(t, p[:-1])
        new = p[-1] + rng.choice(["_", "x", "s", "2"]) if rng.random() < 0.7 else p[-1].upper()
        if new in parent:
            return None
        items2 = [(new if k == p[-1] else k, w) for k, w in parent.items()]
        parent.clear()
        parent.update(items2)
        return op, f"rename {fmt(p)} -> {new}", MUST_FAIL, dump(t)
    if op == "unknown":
        p, m = rng.choice(mappings)
        m["zz_unknown_" + str(rng.randrange(100))] = rng.choice([1, "x", [1], {"a": 1}])
        return op, f"unknown key in {fmt(p)}", MUST_FAIL, dump(t)
    if op == "retype":
        if not numbers:
            return None
        p, v = rng.choice(numbers)
        w = rng.choice(WRONG)
        put(t, p, Raw(w))
        # '~'/'null' on an optional key could be read as "absent" by a lenient reader; docs say a
        # null value is an error wherever a value is expected, so every one of these must fail.
        return op, f"{fmt(p)}: {v!r} -> {w}", MUST_FAIL, dump(t)
    if op == "nan":
        if not numbers:
            return None
        p, v = rng.choice(numbers)
        w = rng.choice(NAN_INF)
        put(t, p, Raw(w))
        return op, f"{fmt(p)}: {v!r} -> {w}", MUST_FAIL, dump(t)
    if op == "huge":
        if not numbers:
            return None
        p, v = rng.choice(numbers)
        w = rng.choice(HUGE)
        put(t, p, Raw(w))
        return op, f"{fmt(p)}: {v!r} -> {w}", MAY_PASS, dump(t)
    if op == "negative":
        if not numbers:
            return None
        p, v = rng.choice(numbers)
        w = rng.choice(NEGATIVE)
        put(t, p, Raw(w))
        return op, f"{fmt(p)}: {v!r} -> {w}", MAY_PASS, dump(t)
    if op == "deep":
        p, v = rng.choice(items)
        depth = rng.choice([5, 50, 500, 5000, 20000])
        put(t, p, Raw(deep(depth, rng.randrange(2))))
        return op, f"{fmt(p)} -> nesting depth {depth}", MUST_FAIL, dump(t)
    if op == "container":
        if not scalars:
            return None
        p, v = rng.choice(scalars)
        w = rng.choice([[v], {"value": v}, [], {}])
        put(t, p, w)
        return op, f"{fmt(p)}: scalar -> {type(w).__name__}", MUST_FAIL, dump(t)
    if op == "swap":
        # a mapping or list where a scalar is expected, or a scalar in place of a mapping
        conts = [(p, v) for p, v in items if isinstance(v, (dict, list)) and v]
        if not conts:
            return None
        p, v = rng.choice(conts)
        put(t, p, rng.choice([1, 0.5, "text", True]))
        return op, f"{fmt(p)}: container -> scalar", MUST_FAIL, dump(t)
    if op == "list_item":
        lists = [(p, v) for p, v in leaves(t) if isinstance(v, list) and v]
        if not lists:
            return None
        p, v = rng.choice(lists)
        choice = rng.randrange(3)
        if choice == 0:
            v.append(copy.deepcopy(v[rng.randrange(len(v))]))
            what = "duplicate last item"
            verdict = MUST_FAIL  # effects are unique, stage names unique, generate once
        elif choice == 1:
            v.clear()
            what = "empty list"
            verdict = MAY_PASS  # effects: [] lacks contacts -> error; stages: [] -> error
        else:
            v.insert(0, rng.choice([None, 7, "??", [[]]]))
            what = "junk item first"
            verdict = MUST_FAIL
        return op, f"{fmt(p)}: {what}", verdict, dump(t)
    if op == "stage_kind":
        stages = t.get("stages") if isinstance(t, dict) else None
        if not isinstance(stages, list) or not stages:
            return None
        k = rng.randrange(len(stages))
        if not isinstance(stages[k], dict):
            return None
        stages[k]["kind"] = rng.choice(["relax", "move_walls", "generate", "consolidate",
                                        "monotonic", "cyclic", "hold", "activate_bonds", "explode"])
        return op, f"stages.{k}.kind -> {stages[k]['kind']}", MAY_PASS, dump(t)
    if op == "duplicate":
        # the same key twice in one mapping: done on the text (a dict cannot hold it)
        text = dump(t)
        lines = text.splitlines(keepends=True)
        cand = [i for i, line in enumerate(lines) if ":" in line and not line.lstrip().startswith("-")
                and not line.rstrip().endswith(":")]
        if not cand:
            return None
        i = rng.choice(cand)
        lines.insert(i + 1, lines[i])
        return op, f"duplicate line {i + 1}: {lines[i].strip()[:60]}", MUST_FAIL, "".join(lines)
    return None


def fmt(path):
    return ".".join(str(p) for p in path) or "(root)"


# ---------------------------------------------------------------------------------------------
# Byte-level mutations (any file)

def mutate_bytes(rng, data, allow_valid_truncation=True):
    op = rng.choice(["empty", "garbage", "truncate", "truncate", "flip", "insert_nul", "bom_junk",
                     "crlf", "huge_line", "utf16", "whitespace"])
    if op == "empty":
        return op, "empty file", MUST_FAIL, b""
    if op == "garbage":
        n = rng.choice([1, 16, 4096, 100000])
        return op, f"{n} random bytes", MUST_FAIL, bytes(rng.randrange(256) for _ in range(n))
    if op == "truncate":
        cut = rng.randrange(1, max(2, len(data)))
        return op, f"truncated at byte {cut} of {len(data)}", MAY_PASS, data[:cut]
    if op == "flip":
        b = bytearray(data)
        for _ in range(rng.choice([1, 3, 20])):
            k = rng.randrange(len(b))
            b[k] = rng.randrange(256)
        return op, "random bytes replaced", MAY_PASS, bytes(b)
    if op == "insert_nul":
        k = rng.randrange(len(data))
        return op, f"NUL byte at {k}", MAY_PASS, data[:k] + b"\x00" + data[k:]
    if op == "bom_junk":
        return op, "BOM + junk line first", MAY_PASS, b"\xef\xbb\xbf\x01\x02junk\n" + data
    if op == "crlf":
        return op, "CRLF line ends", MAY_PASS, data.replace(b"\n", b"\r\n")
    if op == "huge_line":
        k = data.find(b"\n") + 1
        n = rng.choice([1 << 20, (1 << 20) + 10, 3 << 20])
        return op, f"a {n}-byte line", MAY_PASS, data[:k] + b"#" + b"a" * n + b"\n" + data[k:]
    if op == "utf16":
        return op, "UTF-16 encoded (with BOM: YAML allows it)", MAY_PASS, data.decode("latin-1").encode("utf-16")
    return op, "whitespace only", MUST_FAIL, rng.choice([b"\n\n\n", b"   ", b"\t\n", b"# only\n"])


# ---------------------------------------------------------------------------------------------
# CSV mutations

def mutate_csv(rng, text):
    lines = text.splitlines(keepends=True)
    header = next(i for i, line in enumerate(lines) if line.strip() and not line.startswith("#"))
    data = list(range(header + 1, len(lines)))
    op = rng.choice(["value", "value", "value", "header", "row_len", "no_rows", "dup_row",
                     "outside", "overlap", "bytes", "bytes"])
    if op == "bytes":
        return mutate_bytes(rng, text.encode())
    if op == "value":
        i = rng.choice(data)
        cells = [c.strip() for c in lines[i].rstrip("\n").split(",")]
        k = rng.randrange(len(cells))
        w = rng.choice(NAN_INF + HUGE + NEGATIVE + WRONG + ["", "1e-320", "0"])
        cells[k] = w
        lines[i] = ", ".join(cells) + "\n"
        bad = w in NAN_INF or w in WRONG or w == "" or (k == 2 and w in ("0", "-1", "-0.0", "-5",
                                                                            "-1e-300", "-1e300"))
        return op, f"line {i + 1} column {k}: {w!r}", MUST_FAIL if bad else MAY_PASS, "".join(lines).encode()
    if op == "header":
        cols = [c.strip() for c in lines[header].split(",")]
        choice = rng.randrange(4)
        if choice == 0:
            cols[rng.randrange(len(cols))] = rng.choice(["X", "radius", "z", "", "r r"])
        elif choice == 1:
            cols[rng.randrange(len(cols))] = cols[rng.randrange(len(cols))]
            if len(set(cols)) == len(cols):
                return None
        elif choice == 2:
            del cols[rng.choice([0, 1, 2])]
        else:
            cols.append("vx")
        lines[header] = ", ".join(cols) + "\n"
        return op, f"header -> {lines[header].strip()}", MUST_FAIL, "".join(lines).encode()
    if op == "row_len":
        i = rng.choice(data)
        lines[i] = lines[i].rstrip("\n") + rng.choice([", 1", ",", ", , "]) + "\n" \
            if rng.random() < 0.5 else lines[i].rsplit(",", 1)[0] + "\n"
        return op, f"line {i + 1}: wrong number of values", MUST_FAIL, "".join(lines).encode()
    if op == "no_rows":
        return op, "header only", MUST_FAIL, "".join(lines[:header + 1]).encode()
    if op == "dup_row":
        i = rng.choice(data)
        lines.insert(i, lines[i])
        return op, f"line {i + 1} twice (same centre)", MUST_FAIL, "".join(lines).encode()
    if op == "outside":
        i = rng.choice(data)
        cells = [c.strip() for c in lines[i].split(",")]
        cells[rng.randrange(2)] = rng.choice(["-0.5", "0.5", "1e9", "-1e9"])
        lines[i] = ", ".join(cells) + "\n"
        return op, f"line {i + 1}: disk outside the walls", MUST_FAIL, "".join(lines).encode()
    # overlap: one disk on top of another (not identical centre) -- valid input, may pass
    i, j = rng.sample(data, 2)
    ci = [c.strip() for c in lines[i].split(",")]
    cj = [c.strip() for c in lines[j].split(",")]
    cj[0] = repr(float(ci[0]) + 1e-4)
    cj[1] = ci[1]
    lines[j] = ", ".join(cj) + "\n"
    return "overlap", f"line {j + 1} overlaps line {i + 1}", MAY_PASS, "".join(lines).encode()


# ---------------------------------------------------------------------------------------------
# Cases

class Case:
    def __init__(self, index, family, op, what, verdict, files, scene, run):
        self.index, self.family, self.op, self.what, self.verdict = index, family, op, what, verdict
        self.files, self.scene, self.run = files, scene, run  # files: name -> bytes

    def label(self):
        return f"case {self.index} [{self.family}/{self.op}, {self.verdict}] {self.what}"


def build_cases(rng, scenes, csv_text, h5_bytes, n, run_every):
    bases = {name: (text, yaml.safe_load(text)) for name, text in scenes.items()}
    csv_scene_tree = yaml.safe_load(CSV_SCENE)
    cases = []
    families = ["scene"] * 6 + ["scene_bytes", "csv", "csv", "csv_scene", "snapshot"]
    while len(cases) < n:
        index = len(cases)
        family = rng.choice(families)
        run = run_every > 0 and index % run_every == 0
        files = {"packing.csv": csv_text.encode(), "base.h5": h5_bytes}
        if family in ("scene", "scene_bytes"):
            name = rng.choice(sorted(bases))
            text, tree = bases[name]
            if family == "scene":
                m = mutate_tree(rng, tree, False)
                if m is None:
                    continue
                op, what, verdict, out = m
                out = out.encode()
            else:
                op, what, verdict, out = mutate_bytes(rng, text.encode())
            files["scene.yaml"] = out
            cases.append(Case(index, f"{family}:{name}", op, what, verdict, files, "scene.yaml", run))
        elif family == "csv":
            m = mutate_csv(rng, csv_text)
            if m is None:
                continue
            op, what, verdict, out = m
            files["packing.csv"] = out
            files["scene.yaml"] = CSV_SCENE.encode()
            cases.append(Case(index, family, op, what, verdict, files, "scene.yaml", run))
        elif family == "csv_scene":
            m = mutate_tree(rng, csv_scene_tree, True)
            if m is None:
                continue
            op, what, verdict, out = m
            files["scene.yaml"] = out.encode()
            cases.append(Case(index, family, op, what, verdict, files, "scene.yaml", run))
        else:
            op, what, verdict, out = mutate_bytes(rng, h5_bytes)
            if op in ("crlf", "huge_line", "bom_junk", "insert_nul"):
                verdict = MAY_PASS
            files["base.h5"] = out
            files["scene.yaml"] = SNAPSHOT_SCENE.encode()
            cases.append(Case(index, "snapshot_h5", op, what, verdict, files, "scene.yaml", run))
    return cases


def one_line_message(stderr):
    lines = [line for line in stderr.splitlines() if line.strip()]
    return len(lines) == 1 and lines[0].startswith("mhdem: ") and len(lines[0]) > len("mhdem: ")


def execute(cmd, cwd, timeout):
    start = time.monotonic()
    try:
        p = subprocess.run(cmd, cwd=cwd, capture_output=True, timeout=timeout,
                           env=dict(os.environ, OMP_NUM_THREADS="1"))
    except subprocess.TimeoutExpired:
        return None, "", "", time.monotonic() - start
    return (p.returncode, p.stdout.decode("utf-8", "replace"), p.stderr.decode("utf-8", "replace"),
            time.monotonic() - start)


def judge(kind, verdict, rc, out, err):
    """'' if the outcome is acceptable, else why not."""
    if rc is None:
        return "timed out (a hang)"
    if rc < 0:
        return f"killed by signal {-rc}"
    if rc == 2:
        return "" if one_line_message(err) else f"exit 2 without a one-line 'mhdem: ' message: {err!r}"
    if verdict == MUST_FAIL:
        return f"exit {rc}, expected 2 (the input is invalid)"
    if kind == "check":
        if rc == 0:
            return "" if out.startswith("ok: ") else f"exit 0 without 'ok:' ({out!r})"
        return f"exit {rc}, expected 0 or 2"
    if rc in (0, 3):
        return "" if rc == 0 or one_line_message(err) else f"exit 3 without a one-line message: {err!r}"
    return f"exit {rc}, expected 0, 2 or 3"


def capped_run_command(mhdem, scene_bytes):
    """`mhdem run` with every stage's max_steps capped (the scene is valid: `check` said ok)."""
    tree = yaml.safe_load(scene_bytes)
    sets = []
    for k, st in enumerate(tree.get("stages", [])):
        if isinstance(st, dict) and st.get("kind") != "activate_bonds":
            sets += ["--set", f"stages.{k}.max_steps=300"]
    return [mhdem, "run", "scene.yaml", "-o", "out.h5", "--quiet"] + sets


def run_case(case, mhdem, work, timeout):
    d = os.path.join(work, f"case_{case.index}")
    os.makedirs(d, exist_ok=True)
    for name, data in case.files.items():
        with open(os.path.join(d, name), "wb") as f:
            f.write(data)
    results = []
    rc, out, err, dt = execute([mhdem, "check", case.scene], d, timeout)
    results.append(("check", rc, err, judge("check", case.verdict, rc, out, err), dt))
    if case.run:
        if rc == 0:
            try:
                cmd = capped_run_command(mhdem, case.files[case.scene])
            except Exception:  # noqa: BLE001 - a valid scene PyYAML cannot read: not run
                cmd = None
        else:
            cmd = [mhdem, "run", case.scene, "-o", "out.h5", "--quiet"]
        if cmd:
            rrc, rout, rerr, rdt = execute(cmd, d, timeout * 4)
            results.append(("run", rrc, rerr, judge("run", case.verdict, rrc, rout, rerr), rdt))
    failed = any(r[3] for r in results)
    if failed:
        shutil.move(d, os.path.join(work, f"fail_{case.index}"))
    else:
        shutil.rmtree(d, ignore_errors=True)
    return case, results


def make_h5(mhdem, work, csv_text):
    d = os.path.join(work, "base")
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, "packing.csv"), "w") as f:
        f.write(csv_text)
    with open(os.path.join(d, "scene.yaml"), "w") as f:
        f.write("name: base\nparticles: {source: csv, file: packing.csv}\n"
                "walls: {x_min: 0.0, x_max: 0.1, y_min: 0.0, y_max: 0.07}\n"
                "stages:\n  - {name: squeeze, kind: move_walls, wall_velocity: {top: -0.5, right: -0.5},"
                " local_damping: 0.7, end: {duration: 2.0e-3}}\n"
                "outputs: {series_every: 50, snapshot_every: 200}\n")
    subprocess.run([mhdem, "run", "scene.yaml", "-o", "base.h5", "--quiet"], cwd=d, check=True,
                   timeout=120)
    with open(os.path.join(d, "base.h5"), "rb") as f:
        return f.read()


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("mhdem")
    ap.add_argument("scenes")
    ap.add_argument("work")
    ap.add_argument("--seed", type=int, default=20240610)
    ap.add_argument("--cases", type=int, default=1200)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--run-every", type=int, default=25)
    ap.add_argument("--timeout", type=float, default=20.0)
    ap.add_argument("--only", type=int, default=-1, help="run only this case index")
    a = ap.parse_args()
    jobs = max(1, min(a.jobs, 2))  # 2 cores shared: never more than 2 processes
    mhdem = os.path.abspath(a.mhdem)
    shutil.rmtree(a.work, ignore_errors=True)
    os.makedirs(a.work)
    rng = random.Random(a.seed)
    scenes = {}
    for name in sorted(os.listdir(a.scenes)):
        if name.endswith(".yaml"):
            with open(os.path.join(a.scenes, name)) as f:
                scenes[name] = f.read()
    csv_text = csv_base_text(rng)
    h5 = make_h5(mhdem, a.work, csv_text)
    # The unmutated inputs must pass (else every "invalid" verdict below is meaningless).
    base = Case(-1, "base", "none", "unmutated csv scene", MAY_PASS,
                {"packing.csv": csv_text.encode(), "base.h5": h5, "scene.yaml": CSV_SCENE.encode()},
                "scene.yaml", True)
    _, res = run_case(base, mhdem, a.work, a.timeout)
    for kind, rc, err, why, _ in res:
        assert rc == 0, f"unmutated csv scene: {kind} exit {rc}: {err}"
    snap = Case(-2, "base", "none", "unmutated snapshot scene", MAY_PASS,
                {"packing.csv": csv_text.encode(), "base.h5": h5, "scene.yaml": SNAPSHOT_SCENE.encode()},
                "scene.yaml", True)
    _, res = run_case(snap, mhdem, a.work, a.timeout)
    for kind, rc, err, why, _ in res:
        assert rc == 0, f"unmutated snapshot scene: {kind} exit {rc}: {err}"
    for name, text in scenes.items():
        d = tempfile.mkdtemp(dir=a.work)
        with open(os.path.join(d, "scene.yaml"), "w") as f:
            f.write(text)
        rc, out, err, _ = execute([mhdem, "check", "scene.yaml"], d, a.timeout)
        assert rc == 0, f"{name}: unmutated scene fails check: {err}"
        shutil.rmtree(d)

    cases = build_cases(rng, scenes, csv_text, h5, a.cases, a.run_every)
    if a.only >= 0:
        cases = [c for c in cases if c.index == a.only]
    start = time.monotonic()
    failures, stats, slowest = [], {}, (0.0, None)
    with ThreadPoolExecutor(max_workers=jobs) as pool:
        for case, results in pool.map(lambda c: run_case(c, mhdem, a.work, a.timeout), cases):
            for kind, rc, err, why, dt in results:
                key = (kind, case.verdict, "timeout" if rc is None else rc)
                stats[key] = stats.get(key, 0) + 1
                if dt > slowest[0]:
                    slowest = (dt, f"{kind} of {case.label()}")
                if why:
                    failures.append(f"{case.label()}: {kind}: {why} (files: {a.work}/fail_{case.index}; "
                                    f"reproduce: fuzz_inputs.py MHDEM SCENES WORK --seed {a.seed} "
                                    f"--cases {a.cases} --only {case.index})")
                    print("FAIL " + failures[-1], flush=True)
    wall = time.monotonic() - start
    runs = sum(v for (k, _, _), v in stats.items() if k == "run")
    print(f"fuzz: seed {a.seed}, {len(cases)} cases ({runs} also run) in {wall:.1f} s with {jobs} jobs; "
          f"slowest {slowest[0]:.2f} s ({slowest[1]})")
    for key in sorted(stats, key=str):
        print(f"  {key[0]:5s} {key[1]:11s} exit {key[2]}: {stats[key]}")
    if failures:
        print(f"fuzz: {len(failures)} failing case(s)")
        sys.exit(1)
    print("fuzz: every case ended with the expected exit code and message")


if __name__ == "__main__":
    main()
