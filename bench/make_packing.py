#!/usr/bin/python3
"""Writes a benchmark packing as CSV (x,y,r) from the last snapshot of an mhdem result, mirrored
into nx x ny tiles (mirroring keeps the wall-flat boundaries of neighbouring tiles matching).
Prints the --set overrides for the walls of the tiled packing."""
import argparse

import h5py
import numpy as np


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("result")
    ap.add_argument("--tiles", default="1x1", help="NXxNY, e.g. 5x2")
    ap.add_argument("-o", "--output", required=True)
    a = ap.parse_args()
    nx, ny = (int(v) for v in a.tiles.split("x"))
    with h5py.File(a.result, "r") as f:
        snaps = f["snapshots"]
        last = snaps[str(max(int(k) for k in snaps.keys()))]
        x = last["particles/x"][()]
        y = last["particles/y"][()]
        r = last["particles/r"][()]
        left, right, bottom, top = last["walls/position"][()]
    w, h = right - left, top - bottom
    x, y = x - left, y - bottom
    xs, ys, rs = [], [], []
    for i in range(nx):
        tx = x if i % 2 == 0 else w - x
        for j in range(ny):
            ty = y if j % 2 == 0 else h - y
            xs.append(tx + i * w)
            ys.append(ty + j * h)
            rs.append(r)
    data = np.column_stack([np.concatenate(xs), np.concatenate(ys), np.concatenate(rs)])
    np.savetxt(a.output, data, delimiter=",", header="x,y,r", comments="", fmt="%.17g")
    print(f"--set walls.x_min=0 --set walls.x_max={nx * w!r} --set walls.y_min=0 "
          f"--set walls.y_max={ny * h!r}")


if __name__ == "__main__":
    main()
