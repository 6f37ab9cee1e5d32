"""Fig. 7: (a) single-particle settling, DEM vs the drag ODE; (b) Terzaghi isochrones and
(c) degree of consolidation, DEM bed vs the series (CSV from mhdem-validate)."""
import csv

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

settle = {}
with open(snakemake.input.settling) as f:
    for r in csv.DictReader(f):
        settle.setdefault(float(r["reynolds"]), []).append(r)
iso, deg = {}, []
with open(snakemake.input.terzaghi) as f:
    for r in csv.DictReader(f):
        if r["kind"] == "isochrone":
            iso.setdefault(float(r["tv"]), []).append((float(r["z_over_h"]), float(r["dem"]), float(r["theory"])))
        elif r["kind"] == "degree":
            deg.append((float(r["tv"]), float(r["dem"]), float(r["theory"])))

fig, axs = plt.subplots(1, 3, figsize=(14, 4.3))
ax = axs[0]
for k, (re, rows) in enumerate(sorted(settle.items())):
    tau = float(rows[0]["tau_s"])
    vt = float(rows[0]["terminal_ode_m_s"])
    t = [float(r["time_s"]) / tau for r in rows]
    ax.plot(t, [float(r["velocity_ode_m_s"]) / vt for r in rows], color=f"C{k}", lw=1.5,
            label=f"ODE, Re_t = {re:g}")
    ax.plot(t[::3], [float(r["velocity_dem_m_s"]) / vt for r in rows][::3], "o", color=f"C{k}",
            ms=3, label=f"CFD-DEM, Re_t = {re:g}")
ax.set_xlabel("t / tau")
ax.set_ylabel("v / v_terminal")
ax.set_title("(a) single-particle settling")
ax.legend(fontsize=7)
ax = axs[1]
for k, (tv, pts) in enumerate(sorted(iso.items())):
    pts.sort()
    ax.plot([p[2] for p in pts], [p[0] for p in pts], color=f"C{k % 10}", lw=1.2)
    ax.plot([p[1] for p in pts], [p[0] for p in pts], "o", color=f"C{k % 10}", ms=3,
            label=f"T_v = {tv:.2g}")
ax.invert_yaxis()
ax.set_xlabel("u / u0")
ax.set_ylabel("z / H (from the drained face)")
ax.set_title("(b) Terzaghi isochrones (lines: series)")
ax.legend(fontsize=7)
ax = axs[2]
ax.plot([d[0] for d in deg], [d[2] for d in deg], "-", label="Terzaghi series")
ax.plot([d[0] for d in deg], [d[1] for d in deg], "o", label="CFD-DEM")
ax.set_xscale("log")
ax.set_xlabel("T_v")
ax.set_ylabel("U")
ax.set_title("(c) degree of consolidation")
ax.legend()
fig.tight_layout()
fig.savefig(snakemake.output[0], dpi=110)
