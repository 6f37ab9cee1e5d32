#!/usr/bin/python3
"""Determinism (issue 10, item 5): the same scene and seed give bitwise-identical results with 1
and 2 threads, the gridded scene also with 3 (OMP_NUM_THREADS and --threads). Compared: every
dataset (dtype, shape, bytes) and every attribute of every object, /summary included, except
/provenance (code version, host, start time, threads) and the run's clock readings in /summary
(wall_s, cpu_s, timing_*).

Scenes (small, so that the test takes seconds): the shared 400-disk stability specimen, bonded
in place (S_MH 25 %) and cycled undrained at CSR 0.3 for a simulated 4 ms (~8000 steps, bonds,
dashpots, rolling resistance, the servo and the undrained fluid all active), once with the lumped
pore fluid and once with the gridded one (fluid.mode: grid).
usage: determinism.py MHDEM WORKDIR SPECIMEN.h5"""
import os
import subprocess
import sys
import time

import h5py

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from hard_cases import BONDED, activate, cyclic, mh  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from h5_contents import compare  # noqa: E402

def scene(specimen, mode):
    with h5py.File(specimen, "r") as f:
        key = str(int(f["snapshots"].attrs["count"]) - 1)
        left, right, bottom, top = f["snapshots"][key]["walls/position"][()]
    return (f"name: det_{mode}\nseed: 11\n" + BONDED + mh()
            + f"fluid: {{mode: {mode}, pressure: 1.0e7}}\n"
            f"particles: {{source: snapshot, file: {specimen}, snapshot: {key}}}\n"
            f"walls: {{x_min: {left!r}, x_max: {right!r}, y_min: {bottom!r}, y_max: {top!r}}}\n"
            "stages:\n" + activate(0.25)
            + cyclic(1, stress=2.0e5, end="{cycles: 1, duration: 4.0e-3, liquefaction: false}")
            + "outputs: {series_every: 20, snapshot_every: 2000, record: [energy, bond_rates]}\n")


def run(mhdem, work, name, text, threads):
    scene = os.path.join(work, name + ".yaml")
    with open(scene, "w") as f:
        f.write(text)
    out = os.path.join(work, f"{name}_t{threads}.h5")
    start = time.monotonic()
    subprocess.run([mhdem, "run", scene, "-o", out, "--quiet", "--threads", str(threads),
                    "--min-disks-per-thread", "1"],
                   check=True, env=dict(os.environ, OMP_NUM_THREADS=str(threads), OMP_WAIT_POLICY="PASSIVE"))
    with h5py.File(out, "r") as f:  # 1 disk a thread at least: a team of `threads`
        prov = f["provenance"].attrs
        disks = f["snapshots/0/particles/x"].shape[0]
        team = min(int(prov["threads"]), disks // int(prov["min_disks_per_thread"]))
    assert team == threads, f"{out}: /provenance: expected a team of {threads}, got {team}"
    return out, time.monotonic() - start


def main(mhdem, work, specimen):
    os.makedirs(work, exist_ok=True)
    # The gridded scene also on 3 threads: from 2 threads on, its pressure solve runs on the last
    # thread beside the contact passes, which share the pairs unevenly (Simulation::
    # compute_forces); 3 is the case where the other threads split their part.
    for name, text, teams in (("det_lumped", scene(specimen, "lumped"), (2,)),
                              ("det_grid", scene(specimen, "grid"), (2, 3))):
        one, t1 = run(mhdem, work, name, text, 1)
        for threads in teams:
            many, tn = run(mhdem, work, name, text, threads)
            n = compare(one, many)
            with h5py.File(one, "r") as f:
                steps = int(f["summary"].attrs["steps"])
                bonds = int(f["summary"].attrs.get("bond_count", 0))
                snaps = int(f["snapshots"].attrs["count"])
            assert steps >= 2000 and bonds > 0 and snaps >= 3, (steps, bonds, snaps)
            print(f"{name}: {n} datasets and attributes bitwise identical with 1 and {threads} "
                  f"threads ({steps} steps, {bonds} bonds, {snaps} snapshots; {t1:.1f} s and "
                  f"{tn:.1f} s): ok")


if __name__ == "__main__":
    if len(sys.argv) != 4:
        raise SystemExit(__doc__)
    main(*sys.argv[1:])
