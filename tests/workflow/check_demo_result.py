#!/usr/bin/python3
"""Checks the demo scene's result: schema present, the packing reached its targets."""
import sys

import h5py
import numpy as np


def main(path):
    with h5py.File(path, "r") as f:
        assert f.attrs["format"] == "mhdem-result", f.attrs["format"]
        config = f["config"][()].decode()
        assert "demo_compress" in config, "resolved config lacks the scene name"
        assert "skin:" in config, "resolved config lacks the derived neighbour skin"
        prov = f["provenance"].attrs
        assert int(prov["seed"]) == 7, prov["seed"]
        assert prov["code_version"], "empty code version"
        porosity = f["series/porosity"][()]
        ufr = f["series/unbalanced_force_ratio"][()]
        stage = f["series/stage"][()]
        time = f["series/time"][()]
        assert np.all(np.diff(time) > 0), "time not increasing"
        # The compress stage ends at porosity <= 0.18, checked every 50 steps: it overshoots by
        # at most the wall travel of 50 steps (< 0.005 in porosity here).
        end_compress = porosity[stage == 0][-1]
        assert 0.175 <= end_compress <= 0.18, end_compress
        assert ufr[-1] <= 1e-3, ufr[-1]
        snaps = f["snapshots"]
        assert int(snaps.attrs["count"]) == 3, snaps.attrs["count"]
        last = snaps["2"]
        assert last.attrs["stage"] == "relax"
        n = last["particles/x"].shape[0]
        assert n == 1000, n
        coordination = 2 * np.sum(last["contacts/j"][()] >= 0) / n
        assert coordination > 3.0, coordination  # a jammed frictional packing
    print("demo result ok")


if __name__ == "__main__":
    main(sys.argv[1])
