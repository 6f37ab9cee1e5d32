#!/usr/bin/python3
"""Checks of the accuracy_cost sweep (issue 9).

usage: check_accuracy.py dryrun ROOT BUILD PROFILE   the dry runs list every run of the sweep
                                                     (accuracy_cost, and accuracy_knobs without
                                                     the reference run)
       check_accuracy.py outputs ROOT PROFILE        after a run: the CSV, the figure, the trends
       check_accuracy.py knobs ROOT PROFILE          the same for accuracy_knobs' CSV and figure

The trend check: along each knob's list (from its most accurate value to its least), the
deviation of every output from the knob's own most accurate point (dev_*, in units of the
reference value) does not shrink as the knob moves away from its accurate end, to within the chaos
floor (see FLOOR_FACTOR and chaos_floor). The deviation from the reference itself (err_*, what the figure shows)
is not monotone by construction: it also holds the other knobs' offsets from their accurate
ends, which can cancel a knob's own effect. With two values a knob's list has one deviation
(the second value's, >= 0 = the first's): nothing to check; the smoke profile gives the cheap
knobs three."""
import csv
import math
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from check_workflow import SNAKEMAKE, dry_run_counts, not_blank, png_info  # noqa: E402

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
sys.path.insert(0, os.path.join(ROOT, "workflow", "scripts"))
from mhlib import load_yaml as load  # noqa: E402  (reads 1e3 as a number, like the workflow)

KNOBS = ["time_scale", "safety", "particles", "fluid", "coupling"]
OUTPUTS = ["E_d", "lambda_d", "peak_du", "bonds_broken"]
COST = ["wall_s", "cpu_s", "steps"]
COLUMNS = (["knob", "value", "run"] + COST + OUTPUTS + ["dashpot_share"]
           + [f"err_{o}" for o in OUTPUTS] + [f"dev_{o}" for o in OUTPUTS])
# Runs that differ by a time step a few 0.1 % longer (a change no knob setting is meant to
# resolve) end in different granular micro-states: DEM is chaotic, so a macroscopic number has a
# scatter below which a difference in deviation says nothing. The sweep measures it as the range
# (largest minus smallest value) of the base and its "floor" runs (chaos_floor); this factor times
# that range is the tolerance of the trend check. Why 2: a noise-only step fails when one
# deviation (itself a difference of two micro-states) exceeds the other by more than the
# tolerance; with the range of 9 micro-states (the smoke profile's 8 perturbations) that happens
# on 3e-4 of such steps for a Gaussian scatter and 0.5 % for a heavy-tailed one (Student t, 3
# degrees of freedom), 1.3 % and 2.5 % with 4 (the paper profile); a single floor sample against
# the base, as before 2026-12-25, failed 11-12 % of them, and did fail CI on a change of the
# engine's last bits.
FLOOR_FACTOR = 2.0


def settings(root, profile):
    return load(os.path.join(root, "configs", "profiles", f"{profile}.yaml"))["accuracy"]


def unique_runs(acc, reference=True):
    """The distinct runs the sweep needs, computed from the profile independently of the rules."""
    base = acc["base"]
    runs = {tuple(sorted(base.items()))}
    if reference:
        runs.add(tuple(sorted({k: v[0] for k, v in acc["knobs"].items()}.items())))
    for k, values in acc["knobs"].items():
        runs |= {tuple(sorted(dict(base, **{k: v}).items())) for v in values}
    runs |= {tuple(sorted(dict(base, safety=base["safety"] * (1 + p)).items()))
             for p in acc["floor_perturbations"]}
    return runs


def check_dry_run(root, build, profile, target, want):
    """The job counts of `snakemake -n TARGET` are `want` ({rule: count})."""
    counts = dry_run_counts(root, build, profile, target)
    bad = {k: (v, counts.get(k)) for k, v in want.items() if counts.get(k) != v}
    assert not bad, f"dry run {target} {profile}: expected/got {bad}"


def check_run_threads(root, build, profile, acc):
    """The reference run on accuracy.reference_threads threads, spinning at its barriers when
    that is more than one (its cores are its own); every other run on the profile's threads with
    passive waits. From the dry run's commands (-p)."""
    cores = 2  # the dry run's --cores, as on this machine: a job gets at most that many threads
    r = subprocess.run([SNAKEMAKE, "accuracy_cost", "-n", "-p", "--forceall", "--cores",
                        str(cores), "--config", f"profile={profile}", f"build_dir={build}"],
                       cwd=root, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr + r.stdout
    reference = {k: v[0] for k, v in acc["knobs"].items()}
    ts, sf = reference["time_scale"], reference["safety"]
    ref_id = (f"run_n{int(reference['particles'])}_ts{float(ts):g}_sf{float(sf):g}_"
              f"{reference['fluid']}_c{int(reference['coupling'])}.yaml -o")
    profile_threads = load(os.path.join(root, "configs", "profiles", f"{profile}.yaml"))["threads"]
    runs = [line for line in r.stdout.splitlines() if "mhbs_cyclic" in line and "/accuracy/run_" in line]
    assert runs, f"dry run accuracy_cost {profile}: no run commands in\n{r.stdout[-2000:]}"
    found = 0
    for line in runs:
        is_ref = ref_id in line
        found += is_ref
        threads = min(cores, int(acc["reference_threads"]) if is_ref else int(profile_threads))
        assert f"OMP_NUM_THREADS={threads} " in line and f"--threads {threads} " in line, line
        assert ("OMP_WAIT_POLICY=passive" in line) == (threads == 1), line
    assert found == 1, f"dry run accuracy_cost {profile}: the reference ({ref_id}) {found} times"
    print(f"dry run accuracy_cost {profile}: the reference on {acc['reference_threads']} "
          f"thread(s), {len(runs) - 1} other runs on {profile_threads}: ok")


def dryrun(root, build, profile):
    acc = settings(root, profile)
    check_run_threads(root, build, profile, acc)
    sizes = set(acc["knobs"]["particles"]) | {acc["base"]["particles"]}
    profile_n = load(os.path.join(root, "configs", "profiles", f"{profile}.yaml"))["particles"]
    specimens = len(sizes - {profile_n})
    runs = len(unique_runs(acc))
    check_dry_run(root, build, profile, "accuracy_cost",
                  {"accuracy_run": runs, "accuracy_specimen": specimens, "accuracy_table": 1,
                   "accuracy_cost": 1})
    print(f"dry run accuracy_cost {profile}: {runs} runs, {specimens} extra specimens: ok")
    runs = len(unique_runs(acc, reference=False))
    check_dry_run(root, build, profile, "accuracy_knobs",
                  {"accuracy_run": runs, "accuracy_specimen": specimens,
                   "accuracy_knobs_table": 1, "accuracy_knobs": 1})
    print(f"dry run accuracy_knobs {profile}: {runs} runs (no reference): ok")


def number(row, key):
    try:
        return float(row[key])
    except (KeyError, ValueError):
        return float("nan")


def check_dashpot_share(acc, by):
    """physics.md §7.3: dashpot forces grow with the velocity, so over the same strain path the
    dashpots dissipate in proportion to the loading rate, and their share of a cycle's dissipation
    grows with time_scale. Between two values r = ts_hi / ts_lo apart the share must grow by at
    least r / 2 (the quasi-static viscous work grows by r; the other mechanisms, rate-independent
    to first order, may grow too: they change by a few tens of % along the knob) and at most r^2
    (the ringing after each reversal: its kinetic energy, dissipated in the dashpots, grows with
    the square of the wall speed). A point whose sample failed before completing a cycle (no E_d:
    the paper sample at time_scale 3162 and 10000, docs/accuracy.md) has no cycle to take a share
    of: it is left out, said so, and the points on either side are compared."""
    points = []
    for v in sorted(acc["knobs"]["time_scale"], key=float):
        row = by[("time_scale", str(v))]
        if math.isfinite(number(row, "E_d")):
            points.append((float(v), number(row, "dashpot_share")))
        else:
            print(f"dashpot_share  time_scale {float(v):g}: no complete cycle (the sample failed): left out")
    assert len(points) >= 2, "dashpot_share: fewer than two time_scale points with a complete cycle"
    for (lo, share_lo), (hi, share_hi) in zip(points, points[1:]):
        r, growth = hi / lo, share_hi / share_lo
        ok = math.isfinite(growth) and r / 2 <= growth <= r * r
        print(f"dashpot_share  time_scale {lo:g} -> {hi:g}: {share_lo:.4g} -> {share_hi:.4g}, x{growth:.3g} "
              f"(rate x{r:.3g}; expected x{r / 2:.3g} to x{r * r:.3g}): {'ok' if ok else 'FAIL'}")
        assert ok, f"dashpot_share along time_scale {lo:g} -> {hi:g}: x{growth:.3g}, expected x{r / 2:.3g}-x{r * r:.3g}"


def read_table(root, profile, name, columns, reference, error):
    """figures/<profile>/<name>.png drawn and <name>.csv with a row per knob value, the base, the
    floor runs and (if reference) the reference, every column, finite costs, and an output
    undefined only where the run completed no cycle (its `error` column, err or dev, is then
    inf). Returns the settings and the rows."""
    acc = settings(root, profile)
    fig = os.path.join(root, "figures", profile)
    png = os.path.join(fig, f"{name}.png")
    w, h = png_info(png)
    share = not_blank(png)
    assert w >= 600 and h >= 300 and share >= 0.01, f"{png}: {w} x {h} px, {share:.3%} drawn"
    rows = list(csv.DictReader(open(os.path.join(fig, f"{name}.csv"))))
    want_rows = (1 + len(acc["floor_perturbations"]) + int(reference)
                 + sum(len(v) for v in acc["knobs"].values()))
    assert len(rows) == want_rows, f"{name}.csv: {len(rows)} rows, expected {want_rows}"
    missing = [c for c in columns if c not in rows[0]]
    assert not missing, f"{name}.csv: missing columns {missing}"
    for r in rows:
        bad = [c for c in COST if not (math.isfinite(number(r, c)) and number(r, c) > 0)]
        bad += [o for o in OUTPUTS if not math.isfinite(number(r, o)) and number(r, f"{error}_{o}") != math.inf]
        bad += [c for c in columns if c.startswith(("err_", "dev_")) and math.isnan(number(r, c))]
        assert not bad, f"{name}.csv: {r['knob']} {r['value']}: not finite: {bad}"
    return acc, rows


def outputs(root, profile):
    acc, rows = read_table(root, profile, "accuracy_cost", COLUMNS, True, "err")
    by = {(r["knob"], r["value"]): r for r in rows}
    ref = next(r for r in rows if r["knob"] == "reference")
    checked = check_trends(acc, rows, lambda o, k: ref)
    check_dashpot_share(acc, by)
    total = sum(number(r, "wall_s") for r in {r["run"]: r for r in rows}.values())
    print(f"accuracy_cost {profile}: {len(rows)} rows, {len({r['run'] for r in rows})} runs, "
          f"{total:.0f} s of run wall time, {checked} trend checks monotone: ok")


def knobs(root, profile):
    """accuracy_knobs: the rows of accuracy_cost but the reference's, no err_*, each dev_* in
    units of its knob's accurate-end value; the same trend and dashpot checks."""
    columns = [c for c in COLUMNS if not c.startswith("err_")]
    acc, rows = read_table(root, profile, "accuracy_knobs", columns, False, "dev")
    extra = [c for c in rows[0] if c.startswith("err_")]
    assert not extra, f"accuracy_knobs.csv: columns of the reference without one: {extra}"
    assert not any(r["knob"] == "reference" for r in rows), "accuracy_knobs.csv: a reference row"
    by = {(r["knob"], r["value"]): r for r in rows}
    tops = {k: by[(k, str(acc["knobs"][k][0]))] for k in KNOBS}
    checked = check_trends(acc, rows, lambda o, k: tops[k])
    check_dashpot_share(acc, by)
    print(f"accuracy_knobs {profile}: {len(rows)} rows, {checked} trend checks monotone: ok")


def chaos_floor(acc, rows, output):
    """The scatter of an output over micro-states: the range of its values in the base run and
    the floor runs (one per accuracy.floor_perturbations value, each checked present)."""
    floors = [r for r in rows if r["knob"] == "floor"]
    values = sorted(float(r["value"]) for r in floors)
    want = sorted(float(p) for p in acc["floor_perturbations"])
    assert values == want, f"floor rows for perturbations {values}, expected {want}"
    xs = [number(r, output) for r in floors + [next(r for r in rows if r["knob"] == "base")]]
    return max(xs) - min(xs)


def check_trends(acc, rows, scale_row):
    """Along each knob, dev_* does not shrink away from the accurate end, to within the chaos
    floor in the same units (scale_row(output, knob): the row whose value the dev_* are in units
    of). Returns how many steps were checked."""
    by = {(r["knob"], r["value"]): r for r in rows}
    problems, checked = [], 0
    for o in OUTPUTS:
        floor = chaos_floor(acc, rows, o)
        for k in KNOBS:
            x = number(scale_row(o, k), o)
            scale = max(abs(x), 1.0) if o == "bonds_broken" else abs(x)
            tol = FLOOR_FACTOR * floor / scale
            values = acc["knobs"][k]
            devs = [number(by[(k, str(v))], f"dev_{o}") for v in values]
            assert devs[0] == 0.0, f"{k}: the accurate end deviates from itself: {devs[0]}"
            for a in range(1, len(devs) - 1):  # a less accurate, a + 1 the next value further out
                ok = devs[a + 1] >= devs[a] - tol
                checked += 1
                print(f"{o:12s} {k:10s} from {values[0]!s:>8}: {values[a]!s:>8} -> {values[a + 1]!s:<8} "
                      f"deviation {devs[a]:.4g} -> {devs[a + 1]:.4g} (tolerance {tol:.3g}): "
                      f"{'ok' if ok else 'FAIL'}")
                if not ok:
                    problems.append(f"{o} along {k}: {devs[a]:.4g} -> {devs[a + 1]:.4g}")
    assert checked > 0, "no knob with three values: the trend check would check nothing"
    assert not problems, f"deviations that shrink away from the accurate end: {problems}"
    return checked


if __name__ == "__main__":
    {"dryrun": lambda: dryrun(*sys.argv[2:5]), "outputs": lambda: outputs(*sys.argv[2:4]),
     "knobs": lambda: knobs(*sys.argv[2:4])}[sys.argv[1]]()
