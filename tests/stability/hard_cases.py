#!/usr/bin/python3
"""Hard cases of issue 10 (item 1), each run to its end through the CLI and checked for: no NaN or
Inf in any series or snapshot, bounded kinetic energy, every disk inside the walls, the particle
count conserved (stability_checks.py). The energy balance is a separate command (`energy`), run
by its own CTest test on the result of the case.

usage: hard_cases.py run MHDEM WORKDIR CASE     (CASE = specimen first: the shared 400-disk specimen)
       hard_cases.py energy WORKDIR CASE
The numbers each case measured are printed as 'CASE: key=value ...' lines (docs/robustness.md)."""
import os
import subprocess
import sys
import time

import h5py
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
sys.path.insert(0, os.path.join(ROOT, "workflow", "scripts"))
import stability_checks as checks  # noqa: E402
from snapshot_source import snapshot_source  # noqa: E402
from mhlib import load_yaml  # noqa: E402  (the workflow's reader of the profiles)

# The study's calibration (docs/calibration.md), as in configs/scenes/undrained_cyclic_mhbs.yaml.
def mh(temperature=283.0, q_ref=1.5e7):
    return (f"mh: {{temperature: {temperature}, strength: {{form: linear, linear: {{q_ref: {q_ref}}}}}, "
            f"rate: {{sign_fix: true, min_rate: 1.0}}}}\n")


# The cases on an automatic time step run at the study's: the workflow profiles' safety factor
# (a fixed-step case accepts it and ignores it, docs/configs.md).
def _profile_safety(name):
    return float(load_yaml(os.path.join(ROOT, "configs", "profiles", f"{name}.yaml"))["safety"])


SAFETY = _profile_safety("paper")
assert _profile_safety("smoke") == SAFETY, "the profiles' safety differ: which do the cases test?"

BONDED = "effects: [contacts, rolling_resistance, viscous_damping, bonds, pore_fluid]\n"
SAND = "effects: [contacts, rolling_resistance, viscous_damping, pore_fluid]\n"
LUMPED = "fluid: {mode: lumped, pressure: 1.0e7}\n"


def cyclic(cycles, csr=0.3, stress=1.0e6, name="cyclic", end=None, extra=""):
    end = end or f"{{cycles: {cycles}, liquefaction: true}}"
    return (f"  - {{name: {name}, kind: cyclic, drainage: undrained, strain_rate: 1.6667e-4, "
            f"time_scale: 1000, stress: {stress}, amplitude: stress_ratio, stress_ratio: {csr}, "
            f"end: {end}, max_steps: 20000000{extra}}}\n")


def consolidate(name, stress):
    return (f"  - {{name: {name}, kind: consolidate, stress: {stress}, local_damping: 0.7, "
            f"max_steps: 4000000}}\n")


def activate(saturation=0.25):
    return (f"  - {{name: activate, kind: activate_bonds, bonding: {{saturation: {saturation}, "
            f"min_thickness_floor: 5.0e-4}}}}\n")


def from_specimen(work, stage="c02"):
    """particles + walls of the shared specimen's end snapshot of `stage`."""
    return snapshot_source(os.path.join(work, "specimen.h5"), stage,
                           " (run the specimen case first)")


def ucm(count, dmin=6.0e-3, dmax=9.0e-3, void_ratio=0.25):
    return (f"particles: {{source: generate, count: {count}, diameter: {{min: {dmin}, max: {dmax}}}}}\n",
            f"  - {{name: generate, kind: generate, ucm: {{void_ratio: {void_ratio}}}, friction: 0.1, "
            f"local_damping: 0.7, max_steps: 20000000}}\n")


SNAPS = "outputs: {{series_every: {every}, snapshot_every: {snap}}}\n"


def case_specimen(work):
    """The shared specimen: 400 disks by UCM, drained at 0.2 MPa under p0 = 10 MPa."""
    particles, gen = ucm(400)
    return ("seed: 7\n" + SAND + LUMPED + particles + "stages:\n" + gen + consolidate("c02", 2.0e5)
            + SNAPS.format(every=1000, snap=0))


def case_stiff_bonds(work):
    """The stiffest bonds of the study: T = 268 K, S_MH = 50 %, sigma'_c = 3 MPa, automatic step;
    one undrained cycle at CSR 0.3 (q_cyc = 1.8 MPa)."""
    return ("seed: 7\n" + BONDED + mh(268.0) + LUMPED + from_specimen(work) + "stages:\n"
            + consolidate("settle", 2.0e5) + activate(0.5) + consolidate("c3", 3.0e6)
            + cyclic(1, stress=3.0e6) + SNAPS.format(every=100, snap=20000))


def case_stiff_fluid(work):
    """The stiffest undrained fluid: sea water at p0 = 13 MPa (10 MPa back pressure + the 3 MPa an
    undrained test at sigma'_c = 3 MPa can add: K_f rises with p), the densest sample (the shared
    specimen consolidated to the study's highest sigma'_c = 3 MPa), lumped undrained fluid through
    two cycles of the sand at CSR 0.3 (q_cyc = 1.8 MPa). (A gridded variant, UCM void ratio 0.2,
    took > 6 min here and was dropped; the gridded fluid is exercised by large_20000 and the
    determinism test.)"""
    return ("seed: 7\n" + SAND + "fluid: {mode: lumped, pressure: 1.3e7}\n" + from_specimen(work)
            + "stages:\n" + consolidate("c3", 3.0e6) + cyclic(2, stress=3.0e6)
            + SNAPS.format(every=100, snap=20000))


def case_liquefaction(work):
    """Pure sand cycled through liquefaction: undrained cycles at CSR 0.45 (0.3 did not liquefy
    the 400-disk specimen in 30 cycles: p'_min 0.59 MPa) until the criterion
    (p' <= 5 % p'_0), then cycling goes on with the criterion off (p' -> 0, contacts vanishing)
    for a simulated 0.03 s with the inertial-number stop lifted."""
    return ("seed: 7\n" + SAND + LUMPED + from_specimen(work) + "stages:\n"
            + consolidate("c1", 1.0e6) + cyclic(30, csr=0.45)
            + cyclic(0, csr=0.45, name="through", end="{cycles: 30, duration: 0.03, liquefaction: false}",
                     extra=", inertial_warning: 1.0e9, inertial_error: 1.0e9")
            + SNAPS.format(every=100, snap=10000))


def case_monotonic_breakage(work):
    """Monotonic drained MHBS compression to 10 % axial strain with mass bond breakage: q_ref
    lowered 10x to 1.5 MPa (from the calibrated 15 MPa) so that most bonds break."""
    return ("seed: 7\n" + BONDED + mh(283.0, q_ref=1.5e6) + LUMPED + from_specimen(work) + "stages:\n"
            + consolidate("settle", 2.0e5) + activate(0.25) + consolidate("c1", 1.0e6)
            + "  - {name: shear, kind: monotonic, strain_rate: 1.6667e-4, time_scale: 1000, "
              "stress: 1.0e6, end: {axial_strain: 0.1}, max_steps: 20000000}\n"
            + SNAPS.format(every=200, snap=50000))


def case_low_confinement(work):
    """sigma'_c = 0.1 MPa against p0 = 10 MPa: MHBS bonded at 0.2 MPa, unloaded to 0.1 MPa (total
    wall stress 10.1 MPa, 1 % of it effective), three undrained cycles at CSR 0.3 (q_cyc = 60 kPa)."""
    return ("seed: 7\n" + BONDED + mh() + LUMPED + from_specimen(work) + "stages:\n"
            + consolidate("settle", 2.0e5) + activate(0.25) + consolidate("c01", 1.0e5)
            + cyclic(3, stress=1.0e5) + SNAPS.format(every=100, snap=20000))


def case_size_ratio(work):
    """Size ratio 1:5 (diameters 2-10 mm, the smallest disk 1/25 of the largest's mass), MHBS
    bonded at 0.2 MPa, one undrained cycle at 1 MPa."""
    particles, gen = ucm(400, dmin=2.0e-3, dmax=1.0e-2)
    return ("seed: 7\n" + BONDED + mh() + LUMPED + particles + "stages:\n" + gen
            + consolidate("c02", 2.0e5) + activate(0.25) + consolidate("c1", 1.0e6)
            + cyclic(1) + SNAPS.format(every=100, snap=20000))


def case_large(work):
    """20 000 disks (random placement in a 1 x 2 m box), gridded pore fluid: 2000 steps of wall
    compression at 0.5 m/s and 1000 of relaxation."""
    return ("seed: 7\neffects: [contacts, rolling_resistance, viscous_damping, pore_fluid]\n"
            "fluid: {mode: grid, pressure: 1.0e7}\n"
            "particles: {source: generate, count: 20000, diameter: {min: 6.0e-3, max: 9.0e-3}}\n"
            "walls: {x_min: 0.0, x_max: 1.0, y_min: 0.0, y_max: 2.0}\n"
            "time_step: {mode: fixed, value: 1.5e-6}\nstages:\n"
            "  - {name: squeeze, kind: move_walls, wall_velocity: {left: 0.5, right: -0.5, bottom: 0.5,"
            " top: -0.5}, local_damping: 0.3, end: {duration: 3.0e-3}, max_steps: 2001}\n"
            "  - {name: settle, kind: relax, end: {duration: 1.5e-3}, max_steps: 1001}\n"
            + SNAPS.format(every=100, snap=1000))


UNDAMPED_STEPS = 10_000_000
UNDAMPED_DT = 1.0e-6  # 1/20 of the pair critical step 2 sqrt(m_eff/k) = 2.1e-5 s


def case_undamped(work):
    """1e7 steps of an undamped elastic system: 6 disks bouncing in a fixed box with no damping,
    no friction, no rolling resistance, a linear normal law (kn_over_kun 1)."""
    csv = os.path.join(work, "undamped.csv")
    with open(csv, "w") as f:
        f.write("x, y, r, vx, vy, omega\n"
                "0.010, 0.010, 0.004, 0.30, 0.20, 0\n"
                "0.025, 0.012, 0.005, -0.25, 0.10, 0\n"
                "0.040, 0.010, 0.004, 0.10, -0.30, 0\n"
                "0.012, 0.035, 0.0045, 0.20, -0.15, 0\n"
                "0.028, 0.030, 0.004, -0.10, 0.35, 0\n"
                "0.042, 0.038, 0.005, -0.30, -0.20, 0\n")
    return ("seed: 7\n"
            "materials:\n  particle: {kn: 6.0e8, ks: 4.0e8, kn_over_kun: 1.0, friction: 0.0}\n"
            "  wall: {kn: 6.0e8, ks: 4.0e8, friction: 0.0}\n"
            f"particles: {{source: csv, file: {csv}}}\n"
            "walls: {x_min: 0.0, x_max: 0.05, y_min: 0.0, y_max: 0.05}\n"
            "effects: [contacts]\n"
            f"time_step: {{mode: fixed, value: {UNDAMPED_DT}}}\n"
            "stages:\n"
            f"  - {{name: bounce, kind: relax, local_damping: 0.0, friction: 0.0, end: {{duration: "
            f"{UNDAMPED_STEPS * UNDAMPED_DT!r}}}, max_steps: {UNDAMPED_STEPS + 10}}}\n"
            f"outputs: {{series_every: 10000, snapshot_every: 1000000}}\n")


CASES = {
    "specimen": case_specimen,
    "stiff_bonds": case_stiff_bonds,
    "stiff_fluid": case_stiff_fluid,
    "liquefaction": case_liquefaction,
    "monotonic_breakage": case_monotonic_breakage,
    "low_confinement": case_low_confinement,
    "size_ratio": case_size_ratio,
    "large_20000": case_large,
    "undamped_elastic": case_undamped,
}


def energy_supported(mhdem, scene):
    p = subprocess.run([mhdem, "check", scene, "--set", "outputs.record=[energy]"],
                       capture_output=True, text=True)
    return p.returncode == 0


def report(case, values):
    print(f"{case}: " + " ".join(f"{k}={v:.6g}" if isinstance(v, float) else f"{k}={v}"
                                 for k, v in values.items()), flush=True)


def extra_measures(case, path):
    out = {}
    with h5py.File(path, "r") as f:
        s = f["series"]
        summ = f["summary"].attrs
        stage = s["stage"][()]
        for key in ("bond_count", "bonds_broken", "bond_width_ratio", "bond_width_ratio_clamped",
                    "bond_mean_normal_stiffness", "liquefaction_cycle", "cycles", "q_cyc", "q_f"):
            if key in summ:
                out[key] = float(summ[key])
        if s["pore_pressure_max"][()].max() > 0:
            out["pore_pressure_max_Pa"] = float(s["pore_pressure_max"][()].max())
        last = stage == stage.max()
        out["p_eff_min_last_stage_Pa"] = float(s["p_eff"][()][last].min())
        out["contacts_min_last_stage"] = float(s["contacts"][()][last].min())
        out["axial_strain_max"] = float(np.max(np.abs(s["axial_strain"][()])))
        if case == "undamped_elastic":
            e = s["kinetic_energy"][()] + s["elastic_energy"][()]
            out["energy_J"] = float(e[0])
            out["energy_drift_max"] = float(np.max(np.abs(e / e[0] - 1.0)))
            out["energy_drift_end"] = float(e[-1] / e[0] - 1.0)
            out["recorded_steps"] = int(s["step"][()][-1])
    return out


def run_case(mhdem, work, case):
    os.makedirs(work, exist_ok=True)
    text = f"name: stab_{case}\n" + CASES[case](work)
    scene = os.path.join(work, case + ".yaml")
    with open(scene, "w") as f:
        f.write(text)
    result = os.path.join(work, case + ".h5")
    cmd = [mhdem, "run", scene, "-o", result, "--quiet", "--set", f"time_step.safety={SAFETY}"]
    if case != "specimen":
        if energy_supported(mhdem, scene):
            cmd += ["--set", "outputs.record=[energy]"]
        else:
            print(f"{case}: note: outputs.record: [energy] is not accepted yet; the energy test fails")
    start = time.monotonic()
    p = subprocess.run(cmd, capture_output=True, text=True, env=dict(os.environ, OMP_NUM_THREADS="1"))
    wall = time.monotonic() - start
    assert p.returncode == 0, f"{case}: mhdem run exit {p.returncode}: {p.stderr.strip()}"
    values = checks.check_all(result)
    values.update(extra_measures(case, result))
    values["run_s"] = wall
    if case == "undamped_elastic":
        # Velocity Verlet: the energy error is a random walk of O(dt^2) collision errors (0.5 % at
        # dt = 1e-6 s, 7 % at 2e-6 s over 1e7 steps); 2 % is the bound.
        assert values["recorded_steps"] >= UNDAMPED_STEPS, values["recorded_steps"]
        assert values["energy_drift_max"] <= 2e-2, f"energy drift {values['energy_drift_max']:.3g}"
    if case == "monotonic_breakage":
        assert values["bonds_broken"] >= 0.5 * values["bond_count"], \
            f"only {values['bonds_broken']:.0f} of {values['bond_count']:.0f} bonds broke"
        assert values["axial_strain_max"] >= 0.0999, values["axial_strain_max"]
    if case == "liquefaction":
        # /summary@liquefaction_cycle is the last cyclic stage's (NaN: criterion off there); the
        # first stage must have ended on the liquefaction criterion, before its 30 cycles.
        with h5py.File(result, "r") as f:
            n = int(f["cycles"].attrs["rows"])
            values["cycles_to_liquefaction"] = n
        assert n < 30, "the sand did not liquefy within 30 cycles"
    report(case, values)
    print(f"{case}: stable: finite, calm, inside the walls, {values['disks']} disks kept: ok")


def main():
    if len(sys.argv) == 5 and sys.argv[1] == "run":
        run_case(sys.argv[2], sys.argv[3], sys.argv[4])
    elif len(sys.argv) == 4 and sys.argv[1] == "energy":
        result = os.path.join(sys.argv[2], sys.argv[3] + ".h5")
        values = checks.energy_balance(result)
        report(sys.argv[3] + " energy", values)
        print(f"{sys.argv[3]}: energy balance closes within 1 %: ok")
    else:
        raise SystemExit(__doc__)


if __name__ == "__main__":
    main()
