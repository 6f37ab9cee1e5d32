"""Fig. 12: excess pore pressure against time in the cyclic stage, moments O, A, B, C marked."""
import sys

sys.path.insert(0, snakemake.params.libdir)
import matplotlib  # noqa: E402
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import mhlib  # noqa: E402

r = mhlib.Run(snakemake.input.run)
s = r.stage_series("cyclic", ["time", "excess_pore_pressure", "q"])
t0 = s["time"][0]
moments, named = r.moments()
fig, (a1, a2) = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
a1.plot(s["time"] - t0, s["excess_pore_pressure"] / 1e6, lw=0.8)
a2.plot(s["time"] - t0, s["q"] / 1e6, lw=0.8, color="C2")
for k in ("O", "A", "B", "C"):
    if k in moments:
        t = moments[k]
        du = np.interp(t, s["time"], s["excess_pore_pressure"]) / 1e6
        a1.plot(t - t0, du, "ro")
        a1.annotate(k, (t - t0, du), textcoords="offset points", xytext=(4, 4))
        a2.axvline(t - t0, color="r", lw=0.6, ls=":")
a1.set_ylabel("excess pore pressure (MPa)")
a2.set_ylabel("q (MPa)")
a2.set_xlabel("simulated time in the cyclic stage (s)")
a1.set_title(f"{r.config['name']}: excess pore pressure" +
             ("" if named else " (O-C from the cycle table: no named snapshots in this result)"),
             fontsize=9)
for a in (a1, a2):
    a.grid(alpha=0.3)
fig.tight_layout()
fig.savefig(snakemake.output[0], dpi=110)
