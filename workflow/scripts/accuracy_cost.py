"""accuracy_cost.csv and accuracy_cost.png (issue 9): for each point of the sweep its cost (wall,
CPU, steps, the --timings parts) and the relative deviation from the reference run of E_d,
lambda_d, the peak excess pore pressure and the number of bonds broken in the cyclic stage
(err_*), and from the same knob's most accurate point (dev_*, the convergence along the knob),
and the dashpots' share of the energy dissipated in the cycles used (physics.md §7.3: the part
of lambda_d that scales with the loading rate).
Without the reference (params.reference false: accuracy_knobs.{csv,png}) there are no err_*, the
dev_* are in units of the knob's own accurate-end value, and the figure draws each knob's dev_*
against wall time.
The floor rows (the base with its time step a little longer, one per accuracy.floor_perturbations
value) deviate from the base (dev_*: samples of the chaos scatter); the figure's dotted line is
the range of the base and floor runs.
A run that completes no cycle (the sample failed) has no E_d or lambda_d: its error is inf."""
import csv
import math
import os
import sys

sys.path.insert(0, snakemake.params.libdir)
import matplotlib  # noqa: E402
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import mhlib  # noqa: E402

PARTS = ["neighbours", "contacts", "bonds", "fluid", "integration", "recorders", "output", "control"]
OUTPUTS = [("E_d", "E_d (mean over the cycles used)"), ("lambda_d", "lambda_d (mean)"),
           ("peak_du", "peak excess pore pressure"), ("bonds_broken", "bonds broken (cyclic stage)")]
KNOB_STYLE = {"time_scale": ("s", "C0"), "safety": ("^", "C1"), "particles": ("D", "C2"),
              "fluid": ("v", "C3"), "coupling": ("P", "C4")}
# Log axes cannot show an error of 0 (a point equal to the reference): such points sit here;
# a failed point (no complete cycle, error inf) sits at FAILED_PLOT, marked "failed".
ERROR_FLOOR_PLOT = 1e-5
FAILED_PLOT = 10.0


def measure(path, first_cycle):
    r = mhlib.Run(path)
    sm = r.summary
    e_d, lam, used = r.cycle_means(first_cycle)
    s = r.stage_series("cyclic", ["time", "excess_pore_pressure"])
    # The stage starts where the previous one ended: its last series row (the first row of the
    # cyclic stage comes series_every steps later, and breaks before it count too).
    i = r.stage_index("cyclic")
    before = r.series["time"][r.series["stage"] < i]
    t0 = float(before[-1]) if len(before) else float("-inf")
    breaks = r.tables.get("bond_breaks", {}).get("time", np.array([]))
    out = {"E_d": e_d, "lambda_d": lam, "cycles_used": used,
           "dashpot_share": r.dashpot_share(first_cycle),
           "peak_du": float(np.max(s["excess_pore_pressure"])) if len(s["time"]) else float("nan"),
           "bonds_broken": float(np.sum(breaks >= t0)),
           "cycles": sm.get("cycles", float("nan")),
           "liquefaction_cycle": sm.get("liquefaction_cycle", float("nan")),
           "wall_s": sm.get("wall_s", float("nan")), "cpu_s": sm.get("cpu_s", float("nan")),
           "steps": sm.get("steps", float("nan")),
           "dt": float(np.median(r.series["time_step"][r.series["stage"] == i]))}
    for p in PARTS:
        out[f"timing_{p}_s"] = sm.get(f"timing_{p}_s", float("nan"))
    return out


def reference_scale(key, ref):
    """What an output's differences are divided by: |reference value|; a count at least 1."""
    return max(abs(ref), 1.0) if key == "bonds_broken" else abs(ref)


def relative_error(x, ref, key):
    if mhlib.finite(ref) and not mhlib.finite(x):
        return float("inf")  # the point has no value (no complete cycle): as wrong as can be
    if not (mhlib.finite(x) and mhlib.finite(ref)):
        return float("nan")
    scale = reference_scale(key, ref)
    return abs(x - ref) / scale if scale > 0 else float("nan")


rows = []
for item in snakemake.params.table.split(";"):
    knob, value, run = item.split("|")
    rows.append({"knob": knob, "value": value, "run": run})
cache = {}
for row in rows:
    if row["run"] not in cache:
        path = next(p for p in snakemake.input if os.path.basename(p) == f"run_{row['run']}.h5")
        cache[row["run"]] = measure(path, snakemake.params.cycles_used_from)
    row.update(cache[row["run"]])
WITH_REFERENCE = bool(snakemake.params.reference)
ref = next(r for r in rows if r["knob"] == "reference") if WITH_REFERENCE else None
first_of_knob = {}
for row in rows:
    first_of_knob.setdefault(row["knob"], row)  # each knob's list starts at its accurate end
first_of_knob["floor"] = first_of_knob["base"]  # a floor run's deviation: one sample of the scatter
for row in rows:
    top = first_of_knob[row["knob"]]
    for key, _ in OUTPUTS:
        if WITH_REFERENCE:
            row[f"err_{key}"] = relative_error(row[key], ref[key], key)
        # deviation from the knob's own accurate end, in units of the reference value (without
        # one: of the accurate end's own value)
        scale = reference_scale(key, (ref or top)[key])
        row[f"dev_{key}"] = (abs(row[key] - top[key]) / scale if mhlib.finite(row[key]) and
                             mhlib.finite(top[key]) else float("inf"))

cols = (["knob", "value", "run", "wall_s", "cpu_s", "steps", "dt", "cycles", "cycles_used",
         "liquefaction_cycle", "E_d", "lambda_d", "dashpot_share", "peak_du", "bonds_broken"]
        + ([f"err_{k}" for k, _ in OUTPUTS] if WITH_REFERENCE else [])
        + [f"dev_{k}" for k, _ in OUTPUTS] + [f"timing_{p}_s" for p in PARTS])
COUNTS = {"steps", "cycles", "cycles_used", "bonds_broken"}


def cell(row, c):
    v = row[c]
    if isinstance(v, str):
        return v
    if c in COUNTS and mhlib.finite(v):
        return str(int(v))
    return "inf" if v == float("inf") else mhlib.fmt(v, 6)


with open(snakemake.output.csv, "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(cols)
    for row in rows:
        w.writerow([cell(row, c) for c in cols])


def pareto(points):
    """The points no other beats in both wall time and error, by increasing wall time."""
    front, best = [], math.inf
    for t, e in sorted(points):
        if e < best:
            front.append((t, e))
            best = e
    return front


def plotted(row, column):
    """Where a point sits on the log axes: failed (inf) at FAILED_PLOT, 0 at ERROR_FLOOR_PLOT."""
    return FAILED_PLOT if row[column] == float("inf") else max(row[column], ERROR_FLOOR_PLOT)


def label_points(ax, sel, xs, ys):
    for r, x, y in zip(sel, xs, ys):
        text = r["value"] + (" failed" if y == FAILED_PLOT else "")
        ax.annotate(text, (x, y), textcoords="offset points", xytext=(4, 3), fontsize=7)


def chaos_floor(key):
    """An output's scatter over micro-states: the range of its values in the base and floor runs."""
    xs = [r[key] for r in rows if r["knob"] in ("base", "floor")]
    return max(xs) - min(xs)


def finish_panel(ax, key, title, scale, ylabel, floor_label):
    """The chaos floor (chaos_floor / scale), log axes, labels."""
    fb = chaos_floor(key) / scale if scale > 0 else float("nan")
    if mhlib.finite(fb):
        ax.axhline(max(fb, ERROR_FLOOR_PLOT), color="0.5", lw=0.8, ls=":", label=floor_label)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("wall time of the run (s)")
    ax.set_ylabel(ylabel)
    ax.set_title(title, fontsize=10)
    ax.grid(alpha=0.3, which="both")


def plot_knobs(axes, base):
    """Without a reference: each knob's deviation from its own accurate end against wall time,
    its points joined from the accurate end outwards."""
    for ax, (key, title) in zip(axes.flat, OUTPUTS):
        for knob, (marker, color) in KNOB_STYLE.items():
            sel = [r for r in rows if r["knob"] == knob][1:]  # the accurate end deviates by 0
            xs = [r["wall_s"] for r in sel]
            ys = [plotted(r, f"dev_{key}") for r in sel]
            ax.plot(xs, ys, marker=marker, color=color, ms=6, lw=1.0, label=knob, zorder=3)
            label_points(ax, sel, xs, ys)
        # One floor for all knobs, in units of the base's value (each knob's deviations are in
        # units of its own accurate end: the same value for safety, fluid and coupling).
        finish_panel(ax, key, title, reference_scale(key, base[key]),
                     "relative deviation from the knob's accurate end",
                     f"chaos floor (range over {FLOOR_RUNS} micro-states / |base|)")
    axes.flat[0].legend(fontsize=7, loc="best")


def plot_reference(axes, base):
    """Each point's error against the reference, against wall time; the Pareto front."""
    for ax, (key, title) in zip(axes.flat, OUTPUTS):
        pts = []
        for knob, (marker, color) in KNOB_STYLE.items():
            sel = [r for r in rows if r["knob"] == knob and r["run"] != ref["run"]]
            xs = [r["wall_s"] for r in sel]
            ys = [plotted(r, f"err_{key}") for r in sel]
            ax.scatter(xs, ys, marker=marker, color=color, s=46, label=knob, zorder=3)
            label_points(ax, sel, xs, ys)
            pts += [(x, y) for x, y in zip(xs, ys) if mhlib.finite(x) and mhlib.finite(y)]
        front = pareto(pts)
        if front:
            ax.step([p[0] for p in front], [p[1] for p in front], where="post", color="k", lw=1.0,
                    ls="--", label="Pareto front", zorder=2)
        ax.scatter([base["wall_s"]], [plotted(base, f"err_{key}")], s=160,
                   facecolors="none", edgecolors="k", lw=1.5, label="profile's setting", zorder=4)
        ax.axvline(ref["wall_s"], color="C7", lw=0.8, ls="-.", label="reference run's wall time")
        finish_panel(ax, key, title, reference_scale(key, ref[key]), "relative error vs reference",
                     f"chaos floor (range over {FLOOR_RUNS} micro-states / |reference|)")
    axes.flat[0].legend(fontsize=7, loc="best")


fig, axes = plt.subplots(2, 2, figsize=(11, 8.5))
base = next(r for r in rows if r["knob"] == "base")
FLOOR_RUNS = sum(r["knob"] in ("base", "floor") for r in rows)  # the base and its perturbations
if WITH_REFERENCE:
    plot_reference(axes, base)
    title = f"What accuracy costs in time (profile {snakemake.params.profile}); errors below"
else:
    plot_knobs(axes, base)
    title = (f"Each numerical knob against its own accurate end (profile "
             f"{snakemake.params.profile}, no reference run); deviations below")
fig.suptitle(f"{title} {ERROR_FLOOR_PLOT:g} drawn at {ERROR_FLOOR_PLOT:g}", fontsize=11)
fig.tight_layout()
fig.savefig(snakemake.output.png, dpi=110)
