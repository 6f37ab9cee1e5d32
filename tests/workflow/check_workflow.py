#!/usr/bin/python3
"""Checks of the Snakemake workflow (issue 8 acceptance).

usage: check_workflow.py lint ROOT BUILD           snakemake --lint: no lint but the conda one
       check_workflow.py dryrun ROOT BUILD PROFILE  the dry run lists every job of the profile
       check_workflow.py outputs ROOT PROFILE       after a run: PNGs, tables, index.html

The conda/container lint is the only one accepted: the software comes from Debian packages
(scripts/packages.txt, ../shared/design/toolchain.md), not from conda or containers."""
import csv
import itertools
import json
import math
import os
import re
import struct
import subprocess
import sys

import yaml

SNAKEMAKE = "/usr/bin/snakemake"
ACCEPTED_LINTS = {"Specify a conda environment or container for each rule."}
FIGURES = ["fig05_rate_dependency", "fig07_validation", "fig08_sample_grid",
           "fig09_sand_liquefaction", "fig11_mhbs_loops", "fig12_excess_pore_pressure",
           "fig13_force_chains", "fig14_fabric", "fig15_apr", "fig16_temperature",
           "fig17_bond_rates_temperature", "fig18_saturation", "fig19_bond_rates_saturation",
           "fig20_confining", "fig21_bond_rates_confining"]
SUMMARY_COLUMNS = ["run", "kind", "T_K", "S_MH", "sigma_c_MPa", "amplitude", "q_f_MPa",
                   "q_cyc_MPa", "E_d_MPa", "lambda_d", "dashpot_share", "liquefaction_cycle",
                   "wall_s"]


def load(path):
    with open(path) as f:
        return yaml.safe_load(f)


def expected_jobs(root):
    """Job counts per rule, derived from the series configs independently of the Snakefile."""
    series = {s: load(os.path.join(root, "configs", "series", f"{s}.yaml")) for s in ("T01", "T02", "T03", "sand")}
    conds = set()
    for s in ("T01", "T02", "T03"):
        d = series[s]
        conds |= set(itertools.product(d["T_K"], d["S_MH"], d["sigma_c_MPa"]))
    sigmas = {float(x) for x in series["sand"]["monotonic_sigma_c_MPa"]} | {float(c[2]) for c in conds}
    n = len(conds)
    return {"specimen": 1, "sand_consolidate": len(sigmas), "sand_monotonic": len(sigmas),
            "sand_cyclic": len(series["sand"]["cyclic_sigma_c_MPa"]), "mhbs_monotonic": n,
            "mhbs_cyclic": 2 * n, "settling": 1, "terzaghi": 1, "material_scene": 1,
            "material_curves": 1, "summary_csv": 1, "trends": 1, "table1_parameters": 1,
            "table2_scheme": 1, "index_html": 1, "all": 1, **{f: 1 for f in FIGURES}}


def lint(root, build):
    r = subprocess.run([SNAKEMAKE, "--lint", "json", "--config", f"build_dir={build}"], cwd=root,
                       capture_output=True, text=True)
    data = json.loads(r.stdout)
    bad = [(rule["rule"] if "rule" in rule else "?", l["title"]) for rule in data["rules"] for l in rule["lints"]
           if l["title"] not in ACCEPTED_LINTS]
    bad += [("snakefile", l["title"]) for sf in data["snakefiles"] for l in sf.get("lints", [sf])]
    assert not bad, f"lints: {bad}"
    print(f"lint: {len(data['rules'])} rules, only the accepted conda/container lint: ok")


def dry_run_counts(root, build, profile, target):
    """{rule: jobs} of `snakemake TARGET -n` (--forceall: every job, even where results exist)."""
    r = subprocess.run([SNAKEMAKE, target, "-n", "--forceall", "--quiet", "rules", "--config",
                        f"profile={profile}", f"build_dir={build}"], cwd=root, capture_output=True,
                       text=True)
    assert r.returncode == 0, r.stderr + r.stdout
    counts = {}
    for line in (r.stdout + r.stderr).splitlines():
        m = re.fullmatch(r"\s*(\w+)\s+(\d+)(\s+\d+\s+\d+)?\s*", line)
        if m and m.group(1) not in ("total", "job"):
            counts[m.group(1)] = int(m.group(2))
    return counts


def dryrun(root, build, profile):
    counts = dry_run_counts(root, build, profile, "all")
    want = expected_jobs(root)
    missing = {k: v for k, v in want.items() if counts.get(k) != v}
    assert not missing, f"dry run of profile {profile}: expected {missing}, got {counts}"
    print(f"dry run {profile}: {sum(counts.values())} jobs, every rule with the expected count: ok")


def png_info(path):
    with open(path, "rb") as f:
        head = f.read(33)
    assert head[:8] == b"\x89PNG\r\n\x1a\n", f"{path}: not a PNG"
    return struct.unpack(">II", head[16:24])


def not_blank(path):
    """The image is not one flat colour: >= 1 % of the pixels differ from the most common one."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.image as mpimg
    import numpy as np
    img = mpimg.imread(path)
    flat = (img[..., :3] * 255).astype(np.uint8).reshape(-1, 3) if img.ndim == 3 else img.reshape(-1, 1)
    _, counts = np.unique(flat, axis=0, return_counts=True)
    return 1.0 - counts.max() / flat.shape[0]


def finite(text):
    try:
        return math.isfinite(float(text))
    except ValueError:
        return False


def outputs(root, profile):
    fig = os.path.join(root, "figures", profile)
    problems = []
    for name in FIGURES:
        path = os.path.join(fig, f"{name}.png")
        if not os.path.exists(path):
            problems.append(f"{name}.png: missing")
            continue
        w, h = png_info(path)
        share = not_blank(path)
        if w < 600 or h < 300:
            problems.append(f"{name}.png: {w} x {h} px, expected at least 600 x 300")
        if share < 0.01:
            problems.append(f"{name}.png: blank ({100 * share:.2f} % of pixels off the background)")
        print(f"{name}.png: {w} x {h}, {100 * share:.1f} % drawn")
    # summary.csv: one row per run, the columns, finite numbers where a kind needs them
    want = expected_jobs(root)
    runs = sum(want[k] for k in ("specimen", "sand_consolidate", "sand_monotonic", "sand_cyclic",
                                 "mhbs_monotonic", "mhbs_cyclic"))
    rows = list(csv.DictReader(open(os.path.join(fig, "summary.csv"))))
    if len(rows) != runs:
        problems.append(f"summary.csv: {len(rows)} rows, expected {runs}")
    missing_cols = [c for c in SUMMARY_COLUMNS if c not in (rows[0].keys() if rows else [])]
    if missing_cols:
        problems.append(f"summary.csv: missing columns {missing_cols}")
    need = {"monotonic_sand": ["q_f_MPa", "sigma_c_MPa", "wall_s"],
            "monotonic_mhbs": ["q_f_MPa", "T_K", "S_MH", "sigma_c_MPa", "wall_s"],
            "cyclic_sand": ["q_cyc_MPa", "E_d_MPa", "lambda_d", "dashpot_share", "sigma_c_MPa", "wall_s"],
            "cyclic_mhbs": ["q_cyc_MPa", "E_d_MPa", "lambda_d", "dashpot_share", "T_K", "S_MH",
                            "sigma_c_MPa", "wall_s"],
            "specimen": ["wall_s"], "consolidation_sand": ["sigma_c_MPa", "wall_s"]}
    for r in rows:
        cols = list(need.get(r["kind"], ["?"]))
        if r["kind"].startswith("cyclic") and finite(r.get("cycles", "")) and float(r["cycles"]) == 0:
            # no complete cycle (liquefied in the first): no E_d, lambda_d, but a liquefaction cycle
            cols = [c for c in cols if c not in ("E_d_MPa", "lambda_d", "dashpot_share")]
            cols.append("liquefaction_cycle")
        for c in cols:
            if c == "?" or not finite(r.get(c, "")):
                problems.append(f"summary.csv: {r['run']} ({r['kind']}): {c} = {r.get(c)!r}, expected a finite number")
        # A share of the dissipated energy (physics.md §7.3): dashpots take part of it, not more.
        share = r.get("dashpot_share", "")
        if finite(share) and not 0.0 <= float(share) <= 1.0:
            problems.append(f"summary.csv: {r['run']}: dashpot_share {share} outside [0, 1]")
        lc = r.get("liquefaction_cycle", "")
        if lc and not finite(lc):
            problems.append(f"summary.csv: {r['run']}: liquefaction_cycle {lc!r} neither empty nor finite")
    # trends.md: a table row per check, each PASS, FAIL or MISSING
    trends = [l for l in open(os.path.join(fig, "trends.md")) if l.startswith("| Fig") or l.startswith("| Abstract")]
    if len(trends) < 25:
        problems.append(f"trends.md: {len(trends)} checks, expected >= 25")
    for l in trends:
        if not re.search(r"\*\*(PASS|FAIL|MISSING)\*\* \|$", l.strip()):
            problems.append(f"trends.md: row without a result: {l.strip()[:80]}")
    # table1 / table2
    t1 = [l for l in open(os.path.join(fig, "table1_parameters.md")) if l.startswith("| ") and not l.startswith("| group")]
    if len(t1) < 25:
        problems.append(f"table1_parameters.md: {len(t1)} rows, expected >= 25")
    t2 = [l for l in open(os.path.join(fig, "table2_scheme.md")) if l.startswith("| T0") or l.startswith("| sand")]
    t2_want = sum(len(load(os.path.join(root, "configs", "series", f"{s}.yaml"))[k]) for s, k in
                  (("T01", "sigma_c_MPa"), ("T02", "T_K"), ("T03", "S_MH"))) + want["sand_monotonic"]
    if len(t2) != t2_want:
        problems.append(f"table2_scheme.md: {len(t2)} rows, expected {t2_want}")
    html = open(os.path.join(fig, "index.html")).read()
    if html.count("data:image/png;base64,") != len(FIGURES):
        problems.append(f"index.html: {html.count('data:image/png;base64,')} embedded images, expected {len(FIGURES)}")
    for p in problems:
        print("FAIL:", p)
    assert not problems, f"{len(problems)} problems"
    print(f"outputs of profile {profile}: {len(FIGURES)} figures, {len(rows)} summary rows, "
          f"{len(trends)} trend checks: ok")


if __name__ == "__main__":
    cmd = sys.argv[1]
    {"lint": lambda: lint(*sys.argv[2:4]), "dryrun": lambda: dryrun(*sys.argv[2:5]),
     "outputs": lambda: outputs(*sys.argv[2:4])}[cmd]()
