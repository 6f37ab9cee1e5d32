"""Figs. 16-21: E_d and lambda_d (what = moduli) or the mean bond strain rates (what =
bond_rates) against the series variable, one line per amplitude (q_cyc,sand, q_cyc,MHBS)."""
import sys

sys.path.insert(0, snakemake.params.libdir)
import matplotlib  # noqa: E402
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import mhlib  # noqa: E402

VAR = {"T_K": ("T (K)", lambda r: r.temperature),
       "S_MH": ("S_MH (%)", lambda r: 100 * r.saturation),
       "sigma_c_MPa": ("sigma'_c (MPa)", lambda r: r.sigma_c / 1e6)}
label, get = VAR[snakemake.params.vary]
data = {"qsand": [], "qmhbs": []}
for path in snakemake.input.runs:
    amp = "qsand" if path.endswith("_qsand.h5") else "qmhbs"
    r = mhlib.Run(path)
    e, lam, n = r.cycle_means(snakemake.params.first)
    br = r.bond_rates()
    data[amp].append((get(r), e / 1e9, lam, br["normal"], br["shear"]))
names = {"qsand": "q_cyc,sand", "qmhbs": "q_cyc,MHBS"}
fig, axs = plt.subplots(1, 2, figsize=(11, 4.2))
for k, amp in enumerate(("qsand", "qmhbs")):
    pts = sorted(data[amp])
    x = [p[0] for p in pts]
    idx = (1, 2) if snakemake.params.what == "moduli" else (3, 4)
    lost = [f"{p[0]:g}" for p in pts if not all(mhlib.finite(p[i]) for i in idx)]
    if lost:  # runs without a complete cycle (or without bonds data): say so on the figure
        names[amp] += f" (no value at {', '.join(lost)}: no complete cycle)"
    if snakemake.params.what == "moduli":
        axs[0].plot(x, [p[1] for p in pts], "o-", color=f"C{k}", label=names[amp])
        axs[1].plot(x, [p[2] for p in pts], "s-", color=f"C{k}", label=names[amp])
    else:
        axs[0].plot(x, [p[3] for p in pts], "o-", color=f"C{k}", label=f"normal, {names[amp]}")
        axs[0].plot(x, [p[4] for p in pts], "s--", color=f"C{k}", label=f"shear, {names[amp]}")
        axs[1].plot(x, [p[3] / p[4] if p[4] else float("nan") for p in pts], "o-", color=f"C{k}",
                    label=names[amp])
if snakemake.params.what == "moduli":
    axs[0].set_ylabel("E_d (GPa)")
    axs[1].set_ylabel("lambda_d")
    title = f"Series {snakemake.params.series}: dynamic modulus and damping ratio"
else:
    axs[0].set_ylabel("mean bond strain rate (%/min, physical time)")
    axs[0].set_yscale("log")
    axs[1].set_ylabel("normal / shear")
    title = f"Series {snakemake.params.series}: mean bond strain rates during cycling"
for a in axs:
    a.set_xlabel(label)
    a.grid(alpha=0.3)
    a.legend(fontsize=7)
    a.ticklabel_format(axis="y", useOffset=False) if a.get_yscale() == "linear" else None
fig.suptitle(title)
fig.tight_layout()
fig.savefig(snakemake.output[0], dpi=110)
