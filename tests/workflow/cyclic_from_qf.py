#!/usr/bin/python3
"""A cyclic scene whose amplitude is a fraction of q_f read from an earlier monotonic result
(amplitude: fraction_of_qf, q_f_from): continues the consolidated specimen of
specimen_consolidate.h5 for one cycle and checks the amplitude it used. The fraction is 1/4:
in 2D extension the sand fails near q = -sigma_3 (1 - 1/K_p), about -0.67 MPa here, so the
paper's 5/6 q_f (1.7 MPa) can only be reached in compression and the test would 'liquefy'.
usage: cyclic_from_qf.py MHDEM SPECIMEN.h5 MONOTONIC.h5 WORKDIR"""
import os
import subprocess
import sys

import h5py


def main(mhdem, specimen, monotonic, work):
    with h5py.File(specimen, "r") as f:
        snaps = f["snapshots"]
        last = max(int(k) for k in snaps.keys())
        left, right, bottom, top = snaps[str(last)]["walls/position"][()]
    with h5py.File(monotonic, "r") as f:
        q_f = float(f["summary"].attrs["q_f"])
    scene = os.path.join(work, "cyclic_from_qf.yaml")
    with open(scene, "w") as out:
        out.write(f"""name: cyclic_from_qf
particles: {{source: snapshot, file: {specimen}, snapshot: {last}}}
walls: {{x_min: {left!r}, x_max: {right!r}, y_min: {bottom!r}, y_max: {top!r}}}
effects: [contacts, rolling_resistance, viscous_damping]
stages:
  - {{name: settle, kind: consolidate, stress: 1.0e6, local_damping: 0.7}}
  - name: cyclic
    kind: cyclic
    strain_rate: 1.6667e-4
    time_scale: 1000
    stress: 1.0e6
    amplitude: fraction_of_qf
    q_cyc_fraction: 0.25
    q_f_from: {monotonic}
    end: {{cycles: 1}}
    max_steps: 20000000
""")
    result = os.path.join(work, "cyclic_from_qf.h5")
    subprocess.run([mhdem, "run", scene, "-o", result, "--quiet"], check=True)
    with h5py.File(result, "r") as f:
        q_cyc = float(f["summary"].attrs["q_cyc"])
        assert f["cycles"].attrs["rows"] == 1, f["cycles"].attrs["rows"]
    # The amplitude is exactly fraction x q_f of the monotonic file (no other arithmetic).
    assert q_cyc == 0.25 * q_f, (q_cyc, q_f)
    print(f"cyclic from q_f: q_f = {q_f:.6g} Pa, q_cyc = {q_cyc:.6g} Pa: ok")


if __name__ == "__main__":
    main(*sys.argv[1:5])
