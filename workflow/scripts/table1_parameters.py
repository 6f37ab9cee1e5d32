"""Table 1: the parameters every run uses, from configs/series/study.yaml and the profile."""
import sys

sys.path.insert(0, snakemake.params.libdir)
import mhlib  # noqa: E402

study = mhlib.load_yaml(snakemake.input.study)
prof = mhlib.load_yaml(snakemake.input.profile)
p, w = study["materials"]["particle"], study["materials"]["wall"]
mh, lin, rate = study["mh"], study["mh"]["strength"]["linear"], study["mh"]["rate"]
b, sp, ld, fl = study["bonding"], study["specimen"], study["loading"], study["fluid"]
rows = [
    ("Particles", "number of disks N", prof["particles"], "-", f"profile {prof['name']} (paper: 6000)"),
    ("Particles", "diameter d_min - d_max", f"{sp['diameter']['min']*1e3:g} - {sp['diameter']['max']*1e3:g}", "mm", "Table 1"),
    ("Particles", "density rho_s", p["density"], "kg/m^3", "Table 1"),
    ("Particles", "normal stiffness K_n^p", p["kn"], "N/m", "Table 1"),
    ("Particles", "shear stiffness K_s^p", p["ks"], "N/m", "Table 1"),
    ("Particles", "K_n^p / K_un^p", p["kn_over_kun"], "-", "Table 1"),
    ("Particles", "friction mu^p", p["friction"], "-", "Table 1"),
    ("Particles", "rolling width ratio beta^p", p["rolling_beta"], "-", "Table 1"),
    ("Walls", "normal / shear stiffness", f"{w['kn']:g} / {w['ks']:g}", "N/m", "Table 1"),
    ("Walls", "friction", w["friction"], "-", "Table 1"),
    ("Damping", "restitution e", study["damping"]["restitution"], "-", f"ASSUMPTION ({study['damping']['calibration']} calibration)"),
    ("Specimen", "UCM layers / U_1 / exponent", f"{sp['ucm']['layers']} / {sp['ucm']['undercompaction']} / {sp['ucm']['exponent']}", "-", "ASSUMPTION (physics.md §5.2)"),
    ("Specimen", "target planar void ratio e_p", sp["ucm"]["void_ratio"], "-", "paper Sec. 4"),
    ("Specimen", "bond activation stress sigma'", sp["activation_stress"] / 1e6, "MPa", "paper Sec. 4"),
    ("Fluid", "back pressure p0", fl["pressure"] / 1e6, "MPa", "Table 1"),
    ("Fluid", "solver", fl["mode"], "-", "lumped undrained (physics.md §6.7)"),
    ("MH", "density", mh["density"], "kg/m^3", "paper Sec. 4.1"),
    ("MH", "q* reference q_ref", lin["q_ref"] / 1e6, "MPa", "calibration (docs/calibration.md)"),
    ("MH", "k_sigma (N_phi = 1 + k_sigma)", lin["k_sigma"], "-", "ASSUMPTION §4.2"),
    ("MH", "k_T", lin["k_t"] / 1e6, "MPa/K", "ASSUMPTION §4.2"),
    ("MH", "k_rho", lin["k_rho"] / 1e6, "MPa", "ASSUMPTION §4.2"),
    ("MH", "rate law a / b / T*", f"{rate['a']} / {rate['b']} / {rate['t_star']}", "- / - / K", "paper Eq. 9"),
    ("MH", "rate sign fix / floor", f"{rate['sign_fix']} / {rate['min_rate']}", "- / %/min", "calibration"),
    ("Bonds", "minimum thickness t0_floor", b["min_thickness_floor"] * 1e3, "mm", "calibration"),
    ("Bonds", "threshold saturation S_MH0", b["threshold_saturation"], "-", "ASSUMPTION §5.4"),
    ("Bonds", "max gap g_max", b["max_gap"], "m", "ASSUMPTION §5.3"),
    ("Loading", "axial strain rate", ld["strain_rate"] * 6000, "%/min", "paper Sec. 4"),
    ("Loading", "time scale (monotonic / cyclic)", f"{prof['time_scale']['monotonic']:g} / {prof['time_scale']['cyclic']:g}", "-", "ASSUMPTION §7.3"),
    ("Numerics", "time-step safety (of sqrt(m / sum k))", prof["safety"], "-", "docs/accuracy.md"),
    ("Loading", "q_cyc / q_f", round(ld["q_cyc_fraction"], 4), "-", "paper Sec. 4 (5/6)"),
    ("Loading", "cycles MHBS / sand (max)", f"{prof['cycles']['mhbs']} / {prof['cycles']['sand']}", "-", f"profile {prof['name']}"),
]
with open(snakemake.output[0], "w") as f:
    f.write(f"# Table 1: model parameters (profile {prof['name']})\n\n")
    f.write("Generated from `configs/series/study.yaml` and `configs/profiles/"
            f"{prof['name']}.yaml`; the result files' `/config` hold every engine value.\n\n")
    f.write("| group | parameter | value | unit | source |\n|---|---|---|---|---|\n")
    for g, n, v, u, s in rows:
        f.write(f"| {g} | {n} | {v:g} | {u} | {s} |\n" if isinstance(v, float) else
                f"| {g} | {n} | {v} | {u} | {s} |\n")
