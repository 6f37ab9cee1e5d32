#!/usr/bin/env python3
"""Checks the recorder datasets of recorders_scene.yaml's result (docs/output-schema.md)."""
import math
import sys

import h5py
import numpy as np

failures = []


def check(ok, what):
    if not ok:
        failures.append(what)
    return ok


with h5py.File(sys.argv[1], "r") as f:
    snaps = f["snapshots"]
    labels = {}
    for k in range(int(snaps.attrs["count"])):
        g = snaps[str(k)]
        labels[g.attrs["label"].decode() if isinstance(g.attrs["label"], bytes) else g.attrs["label"]] = g
    for m in ("O", "A", "B", "C", "D", "strain:1.0e-5", "time:0.0"):
        check(m in labels, f"snapshot {m}: expected, got labels {sorted(labels)}")
    q_cyc = f["summary"].attrs["q_cyc"]
    if "A" in labels:  # the first +q_cyc reversal: q at or just past +q_cyc
        check(labels["A"].attrs["q"] >= q_cyc, f"A: q {labels['A'].attrs['q']} < q_cyc {q_cyc}")
    if "B" in labels:
        check(labels["B"].attrs["q"] <= -q_cyc, f"B: q {labels['B'].attrs['q']} > -q_cyc")
    if "O" in labels:
        check(labels["O"].attrs["axial_strain"] == 0.0, "O: axial strain is not 0")
    for name, g in labels.items():
        c = g["contacts"]
        disk = c["j"][()] >= 0
        fab = g["fabric"]
        check(int(fab.attrs["bins"]) == 12, f"{name}: fabric@bins != 12")
        counts = fab["all/counts"][()]
        check(counts.sum() == disk.sum(), f"{name}: rose counts {counts.sum()} != contacts {disk.sum()}")
        force = fab["force/counts"][()].sum()
        check(force == (disk & (c["fn"][()] != 0)).sum(), f"{name}: force rose count")
        check(fab["bonded/counts"][()].sum() == (c["bonded"][()] == 1).sum(), f"{name}: bonded rose")
        t = fab["all/tensor"][()]
        trace = 1.0 if disk.sum() > 0 else 0.0  # F = 0 without contacts (the start snapshot)
        check(t.shape == (2, 2) and abs(t[0, 0] + t[1, 1] - trace) < 1e-12, f"{name}: trace F")
        a = fab["all/anisotropy"][()]
        check(0.0 <= a < 1.0, f"{name}: anisotropy {a} outside [0, 1) for a dense packing")
        d = fab["all/principal_direction"][()]
        check(0.0 <= d < math.pi, f"{name}: principal direction {d}")
        fc = g["force_chains"]
        check(len(fc["i"]) == (c["fn"][()] != 0).sum(), f"{name}: force chain count")
        check(np.all(np.isfinite(fc["xj"][()])), f"{name}: force chain ends")
        apr = g["apr"]
        check(apr["rate"].shape == (8, 4) and apr["count"][()].sum() == disk.sum(),
              f"{name}: apr shape/count")
        check(np.all(np.isfinite(apr["rate"][()][apr["count"][()] > 0])), f"{name}: apr finite")
    s = f["series"]
    for ch in ("saturation_mh", "bonds", "bonds_broken_tension", "bonds_broken_compression",
               "bonds_broken_shear", "bond_normal_strain_rate", "bond_shear_strain_rate",
               "fabric_anisotropy", "fabric_direction", "fabric_anisotropy_force",
               "fabric_direction_force", "energy_dashpot_normal", "energy_dashpot_tangential",
               "energy_dashpot_rolling", "energy_local_damping", "energy_slip",
               "energy_bond_breakage", "energy_contact_kinks", "boundary_work", "fluid_work",
               "pore_pressure"):
        check(ch in s, f"/series/{ch}: expected, got none")
    if "saturation_mh" in s:
        sat = s["saturation_mh"][()]
        stage = s["stage"][()]
        after = sat[stage >= 2]
        check(len(after) > 0 and abs(after[0] - 0.1) < 0.02, f"saturation after activation {after[:1]}")
    if "energy_local_damping" in s:
        e = s["energy_local_damping"][()]
        check(e[-1] > 0 and np.all(np.diff(e) >= 0), "local damping work not positive/increasing")
        check(s["fluid_work"][()][-1] == 0.0, "fluid work without fluid")
    # The energy split of each cycle (/cycles with record: energy; physics.md §7.3).
    cyc = f["cycles"]
    cols = cyc.attrs["columns"]
    cols = (cols.decode() if isinstance(cols, bytes) else cols).split(",")
    parts = ("W_boundary", "W_fluid", "W_dissipated", "W_stored", "W_dashpot", "W_slip",
             "W_hysteresis", "W_bond_breakage", "W_local_damping", "dashpot_share")
    for col in parts:
        check(col in cols, f"/cycles/{col}: expected with record: energy, got none")
    if all(col in cols for col in parts) and check(len(cyc["cycle"]) == 2, "two cycles"):
        w = {col: cyc[col][()] for col in parts}
        # Per cycle the ledger's balance holds: work in = dissipated + stored. It closes velocity
        # Verlet's discrete energy identity to ~1e-4 of a run's flows (docs/robustness.md,
        # "Energy balance"); 1e-3 of the cycle's dissipation leaves that margin (measured: 1e-6).
        residual = w["W_boundary"] + w["W_fluid"] - w["W_dissipated"] - w["W_stored"]
        check(np.all(np.abs(residual) <= 1e-3 * w["W_dissipated"]),
              f"cycle energy balance: residual {residual} J, dissipated {w['W_dissipated']} J")
        check(np.all(w["W_dissipated"] > 0), "every cycle dissipates")
        check(np.all((w["dashpot_share"] > 0) & (w["dashpot_share"] < 1)),
              f"dashpot_share {w['dashpot_share']}: dashpots and sliding both dissipate")
        check(np.allclose(w["dashpot_share"], w["W_dashpot"] / w["W_dissipated"], rtol=1e-12, atol=0),
              "dashpot_share = W_dashpot / W_dissipated")
        check(np.all(w["W_fluid"] == 0.0), "fluid work without fluid")
        print(f"cycle energy: dissipated {w['W_dissipated']} J, dashpot share {w['dashpot_share']},"
              f" balance residual {residual} J")
    summary = f["summary"].attrs
    for key in ("bond_normal_strain_rate_shearing", "bond_shear_strain_rate_shearing",
                "bond_normal_strain_rate_shearing_percent_per_min",
                "bond_shear_strain_rate_shearing_percent_per_min", "temperature_K",
                "confining_stress", "time_scale"):
        check(key in summary, f"/summary@{key}: expected, got none")
    if "bond_normal_strain_rate_shearing" in summary:
        r = summary["bond_normal_strain_rate_shearing"]
        check(r > 0 and abs(summary["bond_normal_strain_rate_shearing_percent_per_min"] - r * 6.0) < 1e-9 * r * 6,
              "%/min = 1/s x 6000 / time_scale (1000)")
        print(f"bond normal strain rate during shearing: {r:.4g} 1/s")
    check(summary["confining_stress"] == 2.0e5, "confining_stress")

for msg in failures:
    print("FAIL:", msg)
sys.exit(1 if failures else 0)
