#!/usr/bin/python3
"""Checks an example protocol scene's result: the macroscopic series, the stage outcomes."""
import sys

import h5py
import numpy as np

SERIES = ["q", "p_eff", "effective_stress_xx", "effective_stress_yy", "axial_strain",
          "lateral_strain", "volumetric_strain", "void_ratio", "coordination",
          "unbalanced_force_ratio", "kinetic_energy", "contact_stress_xx", "contact_stress_yy",
          "contact_stress_xy", "inertial_number"]


def check(example, path):
    with h5py.File(path, "r") as f:
        for name in SERIES:
            values = f["series"][name][()]
            assert values.size > 10 and np.all(np.isfinite(values)), name
        summary = f["summary"].attrs
        # UCM hits the target void ratio exactly: the last layer is compacted to e_t.
        assert abs(summary["ucm_void_ratio"] - 0.25) < 0.005, summary["ucm_void_ratio"]
        sxx = f["series/stress_xx"][()]
        stage = f["series/stage"][()]
        if example == "specimen_consolidate":
            # The last consolidation stage ends within 0.5 % of 1 MPa (the stage's tolerance).
            assert abs(sxx[-1] / 1e6 - 1) <= 0.005, sxx[-1]
        if example == "monotonic_dry":
            q = f["series/q"][()][stage == 2]
            # q_f is tracked every step, the series sampled every 200: the true peak is at most
            # the change of q over one interval (< 1 % here) above the sampled maximum.
            if summary["q_f_strain"] != 0.05:
                assert q.max() <= summary["q_f"] <= 1.01 * q.max(), (summary["q_f"], q.max())
            assert summary["q_f"] > 0.5e6, summary["q_f"]  # dense sand at 1 MPa
        if example == "cyclic_dry":
            cycles = f["cycles"]
            assert cycles.attrs["rows"] == 3, cycles.attrs["rows"]
            ed = cycles["E_d"][()]
            ld = cycles["lambda_d"][()]
            assert np.all(ed > 1e7) and np.all(ed < 1e10), ed  # 10 MPa..10 GPa: a sand modulus
            assert np.all(ld > 0) and np.all(ld < 0.5), ld
            assert np.all(cycles["q_max"][()] >= 5e5), cycles["q_max"][()]
    print(f"{example}: ok")


if __name__ == "__main__":
    check(sys.argv[1], sys.argv[2])
