#!/usr/bin/python3
"""Checks of the accuracy_cost sweep (issue 9).

usage: check_accuracy.py dryrun ROOT BUILD PROFILE   the dry run lists every run of the sweep
       check_accuracy.py outputs ROOT PROFILE        after a run: the CSV, the figure, the trends

The trend check: along each knob's list (from its most accurate value to its least), the
deviation from the reference of every output does not shrink as the knob moves away from its
accurate end, to within the chaos floor (see FLOOR_FACTOR)."""
import csv
import math
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from check_workflow import SNAKEMAKE, load, not_blank, png_info  # noqa: E402

KNOBS = ["time_scale", "safety", "particles", "fluid", "coupling"]
OUTPUTS = ["E_d", "lambda_d", "peak_du", "bonds_broken"]
COLUMNS = (["knob", "value", "run", "wall_s", "cpu_s", "steps", "E_d", "lambda_d", "peak_du",
            "bonds_broken"] + [f"err_{o}" for o in OUTPUTS])
# Two runs that differ by a 0.1 % longer time step (a change no knob setting is meant to resolve)
# end in different granular micro-states: DEM is chaotic, so a macroscopic number has a scatter
# below which a difference in error says nothing. That scatter, measured by the sweep itself as
# the "floor" run against the base, times this factor, is the tolerance of the trend check (2: the
# floor is one sample of the scatter; two samples' difference can reach twice one).
FLOOR_FACTOR = 2.0


def settings(root, profile):
    return load(os.path.join(root, "configs", "profiles", f"{profile}.yaml"))["accuracy"]


def unique_runs(acc):
    """The distinct runs the sweep needs, computed from the profile independently of the rules."""
    base = acc["base"]
    runs = {tuple(sorted(base.items())), tuple(sorted({k: v[0] for k, v in acc["knobs"].items()}.items()))}
    for k, values in acc["knobs"].items():
        runs |= {tuple(sorted(dict(base, **{k: v}).items())) for v in values}
    runs.add(tuple(sorted(dict(base, safety=base["safety"] * (1 + acc["floor_perturbation"])).items())))
    return runs


def dryrun(root, build, profile):
    acc = settings(root, profile)
    r = subprocess.run([SNAKEMAKE, "accuracy_cost", "-n", "--forceall", "--quiet", "rules",
                        "--config", f"profile={profile}", f"build_dir={build}"], cwd=root,
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr + r.stdout
    counts = {}
    for line in (r.stdout + r.stderr).splitlines():
        m = re.fullmatch(r"\s*(\w+)\s+(\d+)(\s+\d+\s+\d+)?\s*", line)
        if m and m.group(1) not in ("total", "job"):
            counts[m.group(1)] = int(m.group(2))
    sizes = {n for k in ("particles",) for n in acc["knobs"][k]} | {acc["base"]["particles"]}
    profile_n = load(os.path.join(root, "configs", "profiles", f"{profile}.yaml"))["particles"]
    want = {"accuracy_run": len(unique_runs(acc)), "accuracy_specimen": len(sizes - {profile_n}),
            "accuracy_table": 1, "accuracy_cost": 1}
    bad = {k: (v, counts.get(k)) for k, v in want.items() if counts.get(k) != v}
    assert not bad, f"dry run accuracy_cost {profile}: expected/got {bad}"
    print(f"dry run accuracy_cost {profile}: {want['accuracy_run']} runs, "
          f"{want['accuracy_specimen']} extra specimens: ok")


def number(row, key):
    try:
        return float(row[key])
    except (KeyError, ValueError):
        return float("nan")


def outputs(root, profile):
    acc = settings(root, profile)
    fig = os.path.join(root, "figures", profile)
    png = os.path.join(fig, "accuracy_cost.png")
    w, h = png_info(png)
    share = not_blank(png)
    assert w >= 600 and h >= 300 and share >= 0.01, f"{png}: {w} x {h} px, {share:.3%} drawn"
    rows = list(csv.DictReader(open(os.path.join(fig, "accuracy_cost.csv"))))
    want_rows = 3 + sum(len(v) for v in acc["knobs"].values())
    assert len(rows) == want_rows, f"accuracy_cost.csv: {len(rows)} rows, expected {want_rows}"
    missing = [c for c in COLUMNS if c not in rows[0]]
    assert not missing, f"accuracy_cost.csv: missing columns {missing}"
    for r in rows:
        bad = [c for c in COLUMNS[3:] if not math.isfinite(number(r, c))]
        assert not bad, f"accuracy_cost.csv: {r['knob']} {r['value']}: not finite: {bad}"
        assert number(r, "wall_s") > 0 and number(r, "cpu_s") > 0 and number(r, "steps") > 0, r
    by = {(r["knob"], r["value"]): r for r in rows}
    base = next(r for r in rows if r["knob"] == "base")
    floor = next(r for r in rows if r["knob"] == "floor")
    ref = next(r for r in rows if r["knob"] == "reference")
    problems = []
    for o in OUTPUTS:
        scale = max(abs(number(ref, o)), 1.0) if o == "bonds_broken" else abs(number(ref, o))
        tol = FLOOR_FACTOR * abs(number(floor, o) - number(base, o)) / scale
        for k in KNOBS:
            errs = [number(by[(k, str(v))], f"err_{o}") for v in acc["knobs"][k]]
            for a in range(len(errs) - 1):  # a more accurate, a + 1 the next less accurate value
                ok = errs[a + 1] >= errs[a] - tol
                print(f"{o:12s} {k:10s} {acc['knobs'][k][a]!s:>9} -> {acc['knobs'][k][a + 1]!s:<9} "
                      f"error {errs[a]:.4g} -> {errs[a + 1]:.4g} (tolerance {tol:.3g}): "
                      f"{'ok' if ok else 'FAIL'}")
                if not ok:
                    problems.append(f"{o} along {k}: {errs[a]:.4g} -> {errs[a + 1]:.4g}")
    assert not problems, f"errors that shrink away from the accurate end: {problems}"
    total = sum(number(r, "wall_s") for r in {r["run"]: r for r in rows}.values())
    print(f"accuracy_cost {profile}: {len(rows)} rows, {len({r['run'] for r in rows})} runs, "
          f"{total:.0f} s of run wall time, every error trend monotone: ok")


if __name__ == "__main__":
    {"dryrun": lambda: dryrun(*sys.argv[2:5]), "outputs": lambda: outputs(*sys.argv[2:4])}[sys.argv[1]]()
