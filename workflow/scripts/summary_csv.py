"""summary.csv: one row per run (the columns of issue 8 plus a few more)."""
import csv
import os
import sys

sys.path.insert(0, snakemake.params.libdir)
import mhlib  # noqa: E402

COLS = ["run", "kind", "T_K", "S_MH", "sigma_c_MPa", "amplitude", "q_f_MPa", "q_cyc_MPa", "E_d_MPa",
        "lambda_d", "dashpot_share", "liquefaction_cycle", "wall_s", "cycles", "cycles_used",
        "bonds_created", "bonds_broken", "bond_normal_rate_pct_min", "bond_shear_rate_pct_min",
        "particles", "path"]
rows = []
for path in snakemake.input.runs:
    r = mhlib.Run(path)
    rel = os.path.relpath(path, f"results/{snakemake.params.profile}")
    name = rel[:-3].replace("/", "_")
    kinds = [st["kind"] for st in r.stages]
    bonded = "activate_bonds" in kinds
    if "cyclic" in kinds:
        kind = "cyclic_mhbs" if bonded else "cyclic_sand"
    elif "monotonic" in kinds:
        kind = "monotonic_mhbs" if bonded else "monotonic_sand"
    elif "generate" in kinds:
        kind = "specimen"
    else:
        kind = "consolidation_sand"
    sm = r.summary
    row = {"run": name, "kind": kind, "T_K": mhlib.fmt(r.temperature, 6),
           "S_MH": mhlib.fmt(r.saturation, 4), "sigma_c_MPa": mhlib.fmt(r.sigma_c / 1e6, 4),
           "amplitude": "", "q_f_MPa": mhlib.fmt(sm.get("q_f", float("nan")) / 1e6, 6),
           "q_cyc_MPa": "", "E_d_MPa": "", "lambda_d": "", "dashpot_share": "",
           "liquefaction_cycle": "",
           "wall_s": mhlib.fmt(sm.get("wall_s", float("nan")), 5), "cycles": "", "cycles_used": "",
           "bonds_created": mhlib.fmt(sm.get("bond_count", float("nan")), 8),
           "bonds_broken": mhlib.fmt(sm.get("bonds_broken", float("nan")), 8),
           "bond_normal_rate_pct_min": "", "bond_shear_rate_pct_min": "",
           "particles": "", "path": os.path.relpath(path)}
    if kind.startswith("cyclic"):
        row["amplitude"] = "q_cyc_sand" if (name.endswith("_qsand") or not bonded) else "q_cyc_MHBS"
        row["q_cyc_MPa"] = mhlib.fmt(sm.get("q_cyc", float("nan")) / 1e6, 6)
        e, lam, n = r.cycle_means(snakemake.params.first)
        row.update(E_d_MPa=mhlib.fmt(e / 1e6, 6), lambda_d=mhlib.fmt(lam, 6),
                   dashpot_share=mhlib.fmt(r.dashpot_share(snakemake.params.first), 4),
                   liquefaction_cycle=mhlib.fmt(sm.get("liquefaction_cycle", float("nan")), 4),
                   cycles=mhlib.fmt(sm.get("cycles", float("nan")), 4), cycles_used=str(n))
        if bonded:
            br = r.bond_rates()
            row.update(bond_normal_rate_pct_min=mhlib.fmt(br["normal"], 6),
                       bond_shear_rate_pct_min=mhlib.fmt(br["shear"], 6))
    if r.config["particles"].get("source") == "generate":
        row["particles"] = str(r.config["particles"]["count"])
    rows.append(row)
with open(snakemake.output[0], "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=COLS)
    w.writeheader()
    w.writerows(rows)
