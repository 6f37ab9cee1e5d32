"""trends.md: every trend of physics.md §10 checked on this profile's results, with the numbers.
Each check states its criterion; the thresholds are fixed here, never tuned to the results.
A check whose data are absent (e.g. a recorder the engine did not write) is MISSING, not PASS."""
import csv
import math
import sys

sys.path.insert(0, snakemake.params.libdir)
import h5py  # noqa: E402
import numpy as np  # noqa: E402
import mhlib  # noqa: E402

P = snakemake.params
RES = "results/" + P.profile
out = []


def check(fig, trend, criterion, numbers, ok):
    status = "MISSING" if ok is None else ("PASS" if ok else "FAIL")
    out.append((fig, trend, criterion, numbers, status))


def g(x, d=4):
    return mhlib.fmt(x, d) or "nan"


# ---------------------------------------------------------------- summary rows by condition
rows = list(csv.DictReader(open(snakemake.input.summary)))
cyc = {}
for r in rows:
    if r["kind"] == "cyclic_mhbs":
        key = r["run"].replace("mhbs_cyc_", "")
        cyc[key] = r


def val(r, k):
    try:
        return float(r[k])
    except (TypeError, ValueError):
        return float("nan")


def cid(c):
    return f"T{c[0]}_S{c[1]}_s{c[2]}"


def series_points(series, var_index, col):
    pts = {}
    for amp in ("qsand", "qmhbs"):
        pts[amp] = sorted((float(c[var_index]), val(cyc.get(f"{cid(c)}_{amp}", {}), col))
                          for c in P.conditions.get(series, []))
    return pts


def slope_r2(pts):
    x, y = np.array([p[0] for p in pts]), np.array([p[1] for p in pts])
    if len(x) < 2 or not np.all(np.isfinite(y)):
        return float("nan"), float("nan")
    a, b = np.polyfit(x, y, 1)
    ss = np.sum((y - y.mean()) ** 2)
    r2 = 1 - np.sum((y - (a * x + b)) ** 2) / ss if ss > 0 else 1.0
    return a, r2


def fmt_pts(pts, scale=1.0, d=4):
    return ", ".join(f"{x:g}: {g(y * scale, d)}" for x, y in pts)


# ---------------------------------------------------------------- Fig. 7
import csv as _csv  # noqa: E402
settle = list(_csv.DictReader(open(snakemake.input.settling)))
worst, terminal = 0.0, {}
for r in settle:
    tau, t = float(r["tau_s"]), float(r["time_s"])
    v, ve = float(r["velocity_dem_m_s"]), float(r["velocity_ode_m_s"])
    if t >= 0.25 * tau:
        worst = max(worst, abs(v - ve) / abs(ve))
    terminal[r["reynolds"]] = (v, float(r["terminal_ode_m_s"]))
check("Fig. 7a", "single-particle settling matches the drag ODE",
      "max |v_DEM - v_ODE| / v_ODE <= 2 % for t >= tau/4 (issue 5 acceptance)",
      f"worst {100 * worst:.3g} %; final/terminal: " + ", ".join(
          f"Re {k}: {v / vt:.4f}" for k, (v, vt) in terminal.items()), worst <= 0.02)
deg = [(float(r["tv"]), float(r["dem"]), float(r["theory"]))
       for r in _csv.DictReader(open(snakemake.input.terzaghi)) if r["kind"] == "degree"]
errs = [(tv, (u - ut) / ut) for tv, u, ut in deg if any(abs(tv - c) < 0.01 * c for c in (0.05, 0.2, 0.5, 1.0))]
check("Fig. 7b", "1D consolidation matches Terzaghi's series",
      "|U_DEM - U| / U <= 3 % at T_v = 0.05, 0.2, 0.5, 1 (issue 5 acceptance)",
      ", ".join(f"T_v {tv:.2g}: {100 * e:+.2f} %" for tv, e in errs),
      bool(errs) and all(abs(e) <= 0.03 for _, e in errs))

# ---------------------------------------------------------------- Fig. 8
base = mhlib.Run(snakemake.input.base)
with h5py.File(snakemake.input.base) as f:
    n_disks = f["snapshots/0/particles/x"].shape[0]
cells = P.grid["x"] * P.grid["y"]
check("Fig. 8", "consolidated sample with about 12 particles per CFD cell (15 x 30 grid)",
      "N / (15 x 30) in [10, 14]", f"{n_disks} disks / {cells} cells = {n_disks / cells:.3g}",
      10 <= n_disks / cells <= 14)

# ---------------------------------------------------------------- Fig. 9 (sand)
if snakemake.input.sand:
    sand = mhlib.Run(snakemake.input.sand)
    liq = sand.summary.get("liquefaction_cycle", float("nan"))
    ncyc = sand.stages[-1]["end"]["cycles"]
    check("Fig. 9", "pure sand liquefies under undrained cycling at q_cyc,sand",
          f"liquefaction criterion met within the {ncyc} cycles allowed",
          f"liquefaction cycle {g(liq)}; q_cyc {g(sand.summary.get('q_cyc', float('nan')) / 1e6)} MPa",
          mhlib.finite(liq))
    check("Fig. 9", "liquefaction after about 20 cycles",
          "liquefaction cycle in [10, 30]", f"cycle {g(liq)}", mhlib.finite(liq) and 10 <= liq <= 30)
    s = sand.stage_series("cyclic", ["p_eff"])
    ratio = s["p_eff"].min() / s["p_eff"][0]
    check("Fig. 9", "effective stress path migrates to the origin",
          "min p' / p'_0 <= 0.2 in the cyclic stage", f"{ratio:.3g}", ratio <= 0.2)

# ---------------------------------------------------------------- Fig. 11 / 12 (MHBS base)
for label, path in (("q_cyc,sand", snakemake.input.base), ("q_cyc,MHBS", snakemake.input.base_mhbs)):
    r = mhlib.Run(path)
    liq = r.summary.get("liquefaction_cycle", float("nan"))
    c = r.tables.get("cycles", {})
    n = len(c.get("cycle", []))
    check("Fig. 11", f"MHBS base case stays elastic, no liquefaction ({label})",
          "no liquefaction and every requested cycle completed",
          f"{n} of {r.stages[-1]['end']['cycles']} cycles, liquefaction cycle {g(liq)}, bonds broken "
          f"{g(r.summary.get('bonds_broken', float('nan')))} of {g(r.summary.get('bond_count', float('nan')))}",
          (not mhlib.finite(liq)) and n == r.stages[-1]["end"]["cycles"])
    if n >= 2:
        mid = 0.5 * (c["eps_max"] + c["eps_min"])
        amp = c["eps_max"][1] - c["eps_min"][1]
        drift = abs(mid[-1] - mid[1])
        check("Fig. 11", f"loops close after the first cycle ({label})",
              "|mean strain of the last cycle - of cycle 2| <= 10 % of the cycle-2 strain range",
              f"drift {100 * drift:.3g} % strain vs range {100 * amp:.3g} % ({100 * drift / amp:.3g} %)",
              drift <= 0.1 * amp)
    else:
        check("Fig. 11", f"loops close after the first cycle ({label})", "needs >= 2 cycles",
              f"{n} cycles", None if n == 0 else False)
s = base.stage_series("cyclic", ["time", "excess_pore_pressure"])
c = base.tables.get("cycles", {})
if len(c.get("cycle", [])) >= 2:
    du = np.interp(c["start_time"], s["time"], s["excess_pore_pressure"])
    last = (s["time"] >= c["start_time"][-1]) & (s["time"] <= c["end_time"][-1])
    rng = np.ptp(s["excess_pore_pressure"][last])
    drift = du[-1] - du[0]
    check("Fig. 12", "excess pore pressure oscillates without a ratcheting rise",
          "rise of du between the starts of the first and last cycle <= 25 % of its peak-to-peak "
          "range in the last cycle",
          f"du at cycle starts {', '.join(f'{x / 1e3:.4g}' for x in du)} kPa; range {rng / 1e3:.4g} kPa",
          drift <= 0.25 * rng)


# ---------------------------------------------------------------- Fig. 13 / 14 / 15 (snapshots)
def cyclic_snapshots(path):
    """(label, index) of O and of the later moments: named ones, else the snapshot before the
    cyclic stage (O) and its end snapshot (D)."""
    r = mhlib.Run(path)
    named = [(s["label"], s["index"]) for s in r.snapshots if s["label"] in mhlib.MOMENTS]
    if named:
        return named, True
    cyc_name = r.stages[r.stage_index("cyclic")]["name"]
    idx = [s["index"] for s in r.snapshots if s["stage"] == cyc_name]
    before = [s["index"] for s in r.snapshots if s["stage"] != cyc_name]
    return [("O", before[-1]), ("D", idx[-1])], False


snaps, named = cyclic_snapshots(snakemake.input.base)
with h5py.File(snakemake.input.base) as f:
    share, tension_unbonded, aniso, apr_ratio = {}, 0, {}, {}
    for lab_, k in snaps:
        ct = f[f"snapshots/{k}/contacts"]
        j, fn = ct["j"][()], ct["fn"][()]
        nx, ny, bonded = ct["nx"][()], ct["ny"][()], ct["bonded"][()]
        dd = j >= 0
        theta = np.mod(np.arctan2(ny[dd], nx[dd]), np.pi)
        near = (np.minimum(theta, np.pi - theta) <= np.pi / 8) | (np.abs(theta - np.pi / 2) <= np.pi / 8)
        w = np.abs(fn[dd])
        share[lab_] = w[near].sum() / w.sum() if w.sum() > 0 else float("nan")
        tension_unbonded += int(np.sum((fn < 0) & (bonded == 0)))
        fab = f.get(f"snapshots/{k}/fabric/all/anisotropy")
        if fab is not None:
            aniso[lab_] = float(fab[()])
        else:
            n_ = np.stack([nx[dd], ny[dd]])
            F = n_ @ n_.T / max(dd.sum(), 1)
            ev = np.linalg.eigvalsh(F)
            aniso[lab_] = 2 * (ev[-1] - ev[0])
        apr = f.get(f"snapshots/{k}/apr/rate")
        if apr is not None:
            a = np.abs(apr[()])
            a = a[np.isfinite(a)]
            med = np.median(a) if a.size else float("nan")
            apr_ratio[lab_] = a.max() / med if med > 0 else float("inf")
src = "named moments" if named else "snapshots before/after the cyclic stage (no named moments)"
check("Fig. 13", "force chains mainly vertical and horizontal",
      "share of |F_n| on disk-disk contacts whose normal is within 22.5 deg of 0 or 90 deg > 0.5 "
      "at every moment (0.5 for an isotropic network)",
      f"{src}: " + ", ".join(f"{k}: {v:.3f}" for k, v in share.items()),
      all(v > 0.5 for v in share.values()))
check("Fig. 13", "tensile (red) chains only at bonds",
      "no contact with F_n < 0 that is not bonded", f"{tension_unbonded} unbonded tensile contacts",
      tension_unbonded == 0)
da = max(abs(v - aniso[snaps[0][0]]) for v in aniso.values())
check("Fig. 14", "contact fabric hardly changes during cycling",
      "max |a(t) - a(O)| <= 0.05 (fabric anisotropy a = 2 (F1 - F2), all contacts)",
      f"{src}: " + ", ".join(f"{k}: {v:.4f}" for k, v in aniso.items()), da <= 0.05)
check("Fig. 15", "APR evenly distributed, no localisation",
      "max |APR| of a cell <= 5 x the median |APR| of the cells, at every moment",
      ", ".join(f"{k}: {v:.3g}" for k, v in apr_ratio.items()) if apr_ratio else
      "no /snapshots/<k>/apr in the result (recorder not available in this engine build)",
      all(v <= 5 for v in apr_ratio.values()) if apr_ratio else None)


# ---------------------------------------------------------------- Figs. 16-21
def larger_under_sand(series, vi, col):
    p = series_points(series, vi, col)
    pairs = list(zip(p["qsand"], p["qmhbs"]))
    return all(a[1] > b[1] for a, b in pairs), "; ".join(
        f"{a[0]:g}: {g(a[1])} vs {g(b[1])}" for a, b in pairs)


def rel_range(pts):
    y = np.array([p[1] for p in pts])
    return np.ptp(y) / np.mean(y) if len(y) and np.all(np.isfinite(y)) else float("nan")


VI = {"T_K": 0, "S_MH": 1, "sigma_c_MPa": 2}
if "T02" in P.conditions:
    e = series_points("T02", 0, "E_d_MPa")
    lam = series_points("T02", 0, "lambda_d")
    for amp in ("qsand", "qmhbs"):
        a, r2 = slope_r2(e[amp])
        check("Fig. 16", f"E_d decreases almost linearly with T ({amp})",
              "slope of E_d(T) < 0 and R^2 of the linear fit >= 0.8",
              f"E_d (MPa) {fmt_pts(e[amp])}; slope {g(a)} MPa/K, R^2 {g(r2, 3)}", a < 0 and r2 >= 0.8)
        rr = rel_range(lam[amp])
        check("Fig. 16", f"lambda_d changes only slightly with T ({amp})",
              "(max - min) / mean of lambda_d over T <= 20 %",
              f"lambda_d {fmt_pts(lam[amp])}; {100 * rr:.3g} %", rr <= 0.2)
    for col, name in (("E_d_MPa", "E_d"), ("lambda_d", "lambda_d")):
        ok, txt = larger_under_sand("T02", 0, col)
        check("Fig. 16", f"{name} larger under q_cyc,sand than under q_cyc,MHBS",
              f"{name}(q_cyc,sand) > {name}(q_cyc,MHBS) at every T", f"T: sand vs MHBS amplitude {txt}", ok)


def rates_checks(fig, series, var, vi, normal_dir, shear_dir, extra):
    n = series_points(series, vi, "bond_normal_rate_pct_min")
    s = series_points(series, vi, "bond_shear_rate_pct_min")
    allpairs = [(a[1], b[1]) for amp in n for a, b in zip(n[amp], s[amp])]
    check(fig, "mean normal bond strain rate > tangential", "normal > shear in every run",
          "; ".join(f"{amp} {fmt_pts(n[amp])} vs {fmt_pts(s[amp])}" for amp in n) + " (%/min)",
          all(a > b for a, b in allpairs) if allpairs else None)
    for amp in n:
        an, r2 = slope_r2(n[amp])
        as_, _ = slope_r2(s[amp])
        check(fig, f"normal rate {normal_dir} with {var} ({amp})", extra["normal"](an, r2, n[amp]),
              f"slope {g(an)} %/min per unit, R^2 {g(r2, 3)}", extra["normal_ok"](an, r2, n[amp]))
        check(fig, f"tangential rate {shear_dir} with {var} ({amp})", extra["shear"],
              f"slope {g(as_)} %/min per unit", extra["shear_ok"](as_))
    return n, s


if "T02" in P.conditions:
    n, s = rates_checks("Fig. 17", "T02", "T", 0, "increases slightly", "increases slightly", {
        "normal": lambda a, r2, p: "slope > 0", "normal_ok": lambda a, r2, p: a > 0,
        "shear": "slope > 0", "shear_ok": lambda a: a > 0})
    diffs = [abs(a[1] - b[1]) / (0.5 * (a[1] + b[1])) for a, b in zip(n["qsand"], n["qmhbs"])]
    check("Fig. 17", "q_cyc hardly affects the bond strain rates",
          "|normal rate(q_cyc,sand) - (q_cyc,MHBS)| / mean <= 20 % at every T",
          ", ".join(f"{100 * d:.3g} %" for d in diffs), all(d <= 0.2 for d in diffs))

if "T03" in P.conditions:
    e = series_points("T03", 1, "E_d_MPa")
    lam = series_points("T03", 1, "lambda_d")
    for amp in ("qsand", "qmhbs"):
        ratio = e[amp][-1][1] / e[amp][0][1]
        check("Fig. 18", f"E_d increases significantly with S_MH ({amp})",
              "E_d(S_max) / E_d(S_min) >= 1.2", f"E_d (MPa) {fmt_pts(e[amp])}; ratio {g(ratio, 3)}",
              ratio >= 1.2)
        a, _ = slope_r2(lam[amp])
        check("Fig. 18", f"lambda_d decreases with S_MH ({amp})", "slope of lambda_d(S) < 0",
              f"lambda_d {fmt_pts(lam[amp])}; slope {g(a)}", a < 0)
    pairs = list(zip(lam["qsand"], lam["qmhbs"]))
    check("Fig. 18", "the larger q_cyc lowers lambda_d",
          "lambda_d at the larger amplitude < at the smaller, at every S_MH",
          "; ".join(f"{a[0]:g}: {g(a[1])} (sand) vs {g(b[1])} (MHBS)" for a, b in pairs),
          all(b[1] < a[1] for a, b in pairs))
    pairs = list(zip(e["qsand"], e["qmhbs"]))
    d = [abs(a[1] - b[1]) / a[1] for a, b in pairs]
    check("Fig. 18", "q_cyc leaves E_d unchanged", "|E_d(q_cyc,MHBS) - E_d(q_cyc,sand)| / E_d <= 10 %",
          ", ".join(f"{100 * x:.3g} %" for x in d), all(x <= 0.1 for x in d))
    rates_checks("Fig. 19", "T03", "S_MH", 1, "decreases clearly", "decreases slightly", {
        "normal": lambda a, r2, p: "slope < 0 and rate(S_max)/rate(S_min) <= 0.9",
        "normal_ok": lambda a, r2, p: a < 0 and p[-1][1] / p[0][1] <= 0.9,
        "shear": "slope < 0", "shear_ok": lambda a: a < 0})

if "T01" in P.conditions:
    e = series_points("T01", 2, "E_d_MPa")
    lam = series_points("T01", 2, "lambda_d")

    def piece(pts):
        d = {x: y for x, y in pts}
        xs = sorted(d)
        if len(xs) < 3:
            return float("nan"), float("nan")
        lo = [x for x in xs if x <= 1.0]
        hi = [x for x in xs if x >= 1.0]
        s1 = (d[lo[-1]] - d[lo[0]]) / (lo[-1] - lo[0])
        s2 = (d[hi[-1]] - d[hi[0]]) / (hi[-1] - hi[0])
        return s1, s2
    for amp in ("qsand", "qmhbs"):
        s1, s2 = piece(e[amp])
        check("Fig. 20", f"E_d rises steeply from 0.1 to 1 MPa, then slowly to 3 MPa ({amp})",
              "slope(0.1-1) > slope(1-3) > 0", f"E_d (MPa) {fmt_pts(e[amp])}; slopes {g(s1)}, {g(s2)} MPa/MPa",
              s1 > s2 > 0)
        s1, s2 = piece(lam[amp])
        check("Fig. 20", f"lambda_d drops steeply, then slowly ({amp})", "slope(0.1-1) < slope(1-3) < 0",
              f"lambda_d {fmt_pts(lam[amp])}; slopes {g(s1)}, {g(s2)} per MPa", s1 < s2 < 0)
    for col, name in (("E_d_MPa", "E_d"), ("lambda_d", "lambda_d")):
        ok, txt = larger_under_sand("T01", 2, col)
        check("Fig. 20", f"{name} larger under q_cyc,sand", f"{name}(q_cyc,sand) > {name}(q_cyc,MHBS) at every sigma'_c",
              txt, ok)
    rates_checks("Fig. 21", "T01", "sigma'_c", 2, "increases nearly linearly", "increases slightly", {
        "normal": lambda a, r2, p: "slope > 0 and R^2 >= 0.9", "normal_ok": lambda a, r2, p: a > 0 and r2 >= 0.9,
        "shear": "slope > 0", "shear_ok": lambda a: a > 0})

# ---------------------------------------------------------------- abstract: q_cyc over all conditions
lam_pairs, e_pairs = [], []
for key, r in cyc.items():
    if key.endswith("_qsand") and key.replace("_qsand", "_qmhbs") in cyc:
        o = cyc[key.replace("_qsand", "_qmhbs")]
        lam_pairs.append((key[:-6], val(r, "lambda_d"), val(o, "lambda_d"), val(r, "q_cyc_MPa"), val(o, "q_cyc_MPa")))
        e_pairs.append((key[:-6], val(r, "E_d_MPa"), val(o, "E_d_MPa")))
ok = all((lo < ls) == (qo > qs) for _, ls, lo, qs, qo in lam_pairs)
check("Abstract", "a higher q_cyc lowers lambda_d", "lambda_d at the larger q_cyc < at the smaller, every condition",
      "; ".join(f"{k}: {g(ls)} @ {g(qs, 3)} MPa vs {g(lo)} @ {g(qo, 3)} MPa" for k, ls, lo, qs, qo in lam_pairs), ok)
d = [abs(a - b) / a for _, a, b in e_pairs]
check("Abstract", "q_cyc has almost no effect on E_d", "|dE_d| / E_d <= 10 % for every condition",
      f"max {100 * max(d):.3g} %" if d else "no pairs", all(x <= 0.1 for x in d) if d else None)

# ---------------------------------------------------------------- write
npass = sum(1 for o in out if o[4] == "PASS")
with open(snakemake.output[0], "w") as f:
    f.write(f"# Trends of physics.md §10 on profile `{RES.split('/')[-1]}`\n\n")
    f.write(f"{npass} of {len(out)} checks PASS. Criteria are fixed in `workflow/scripts/trends.py`; "
            "E_d and lambda_d are means over cycles >= "
            f"{P.first} (see summary.csv). FAILs are explained in docs/reproduction.md.\n\n")
    f.write("| figure | trend | criterion | numbers | result |\n|---|---|---|---|---|\n")
    for fig, trend, crit, nums, st in out:
        f.write(f"| {fig} | {trend} | {crit} | {nums} | **{st}** |\n")
