"""Fig. 5: q_max of pure MH against the strain rate at the study's temperatures (mhdem-material:
paper Eqs. 8-9 with the study's calibration, and the published sign of a as dashed lines)."""
import csv
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    rows = {}
    with open(path) as f:
        for r in csv.DictReader(f):
            rows.setdefault(float(r["temperature_K"]), []).append(
                (float(r["strain_rate_percent_per_min"]), float(r["q_max_Pa"]) / 1e6))
    return rows


study = read(snakemake.input.study)
published = read(snakemake.input.published)
fig, ax = plt.subplots(figsize=(7, 4.5))
for k, (t, pts) in enumerate(sorted(study.items())):
    c = f"C{k}"
    ax.plot(*zip(*pts), color=c, lw=2, label=f"T = {t:g} K (study: sign_fix)")
    ax.plot(*zip(*published[t]), color=c, lw=1, ls="--", label=f"T = {t:g} K (published a = -3.7)")
ax.set_xscale("log")
ax.axvline(1.0, color="0.6", lw=0.8)
ax.set_xlabel("strain rate (%/min)")
ax.set_ylabel("q_max (MPa)")
ax.set_title("Rate dependency of the MH strength (Eqs. 8-9, sigma_w = 10 MPa)")
ax.legend(fontsize=7, ncol=2)
ax.grid(alpha=0.3)
fig.tight_layout()
fig.savefig(snakemake.output[0], dpi=120)
