#!/usr/bin/python3
"""`mhdem run --timings` (issue 9, item 5): the run with timings is bitwise the run without
(only /summary's clock readings differ), and /summary@timing_<part>_s attributes the run's wall
time to the parts of the step that the scene has.
usage: check_timings.py WITH.h5 WITHOUT.h5 PART_THAT_MUST_COST [...]"""
import math
import os
import sys

import h5py

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "support"))
from h5_contents import compare  # noqa: E402

PARTS = ["neighbours", "contacts", "bonds", "fluid", "integration", "recorders", "output", "control"]


def main(with_timings, without, busy):
    n = compare(with_timings, without)
    print(f"{n} datasets and attributes bitwise identical with and without --timings")
    with h5py.File(with_timings, "r") as f:
        s = dict(f["summary"].attrs)
    with h5py.File(without, "r") as f:
        assert not any(k.startswith("timing_") for k in f["summary"].attrs), "timings without --timings"
    parts = {p: float(s[f"timing_{p}_s"]) for p in PARTS}
    total, wall, cpu = float(s["timing_total_s"]), float(s["wall_s"]), float(s["cpu_s"])
    for p, v in parts.items():
        assert math.isfinite(v) and v >= 0.0, (p, v)
    assert abs(sum(parts.values()) - total) <= 1e-9 * total, (sum(parts.values()), total)
    # The laps run from the first step to the end of the last stage's recording, inside the wall
    # clock of run_stages: their sum cannot exceed it, and misses only the set-up before the first
    # lap and the summary writing after the last (well under half of any run's time; 0.5 is the
    # bound that a missing lap inside the stepping loop, ~ a third of the time or more, breaks).
    assert total <= wall * (1.0 + 1e-9), (total, wall)
    assert total >= 0.5 * wall, f"laps cover {total:.3f} s of {wall:.3f} s"
    assert cpu > 0.0, cpu
    for p in busy:  # the scene's effects: each must have been timed (> 0 s)
        assert parts[p] > 0.0, f"{p}: no time attributed although the scene has it"
    print("  ".join(f"{p} {v:.3f} s" for p, v in parts.items()) + f"  (wall {wall:.3f} s): ok")


if __name__ == "__main__":
    if len(sys.argv) < 3:
        raise SystemExit(__doc__)
    main(sys.argv[1], sys.argv[2], sys.argv[3:])
