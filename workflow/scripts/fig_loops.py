"""Fig. 9 / Fig. 11: stress-strain loops q-eps_a and effective stress paths q-p' of the cyclic
stage (one row per run given)."""
import sys

sys.path.insert(0, snakemake.params.libdir)
import matplotlib  # noqa: E402
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import mhlib  # noqa: E402

paths = [snakemake.input.run] + ([snakemake.input.run2] if "run2" in snakemake.input.keys() else [])
fig, axs = plt.subplots(len(paths), 2, figsize=(11, 4.2 * len(paths)), squeeze=False)
for row, path in enumerate(paths):
    r = mhlib.Run(path)
    s = r.stage_series("cyclic", ["axial_strain", "q", "p_eff"])
    qc = r.summary.get("q_cyc", float("nan")) / 1e6
    liq = r.summary.get("liquefaction_cycle", float("nan"))
    tag = f"{r.config['name']}: q_cyc = {qc:.3g} MPa, " + (
        f"liquefaction in cycle {liq:.0f}" if mhlib.finite(liq) else "no liquefaction")
    a = axs[row][0]
    a.plot(100 * s["axial_strain"], s["q"] / 1e6, lw=0.8)
    a.set_xlabel("axial strain (%)")
    a.set_ylabel("q (MPa)")
    a.set_title(tag, fontsize=9)
    a.grid(alpha=0.3)
    a = axs[row][1]
    a.plot(s["p_eff"] / 1e6, s["q"] / 1e6, lw=0.8, color="C1")
    a.plot(s["p_eff"][0] / 1e6, s["q"][0] / 1e6, "ko", ms=4)
    a.set_xlabel("p' (MPa)")
    a.set_ylabel("q (MPa)")
    a.set_xlim(left=0)
    a.set_title("effective stress path", fontsize=9)
    a.grid(alpha=0.3)
fig.suptitle(snakemake.params.title)
fig.tight_layout()
fig.savefig(snakemake.output[0], dpi=110)
