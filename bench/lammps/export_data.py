#!/usr/bin/python3
"""Writes a LAMMPS data file (atom_style sphere, 2D) for a packing CSV (x,y,r) in a wall box.

Disks of thickness L_z = 1 m have mass rho pi r^2; LAMMPS' sphere style takes a 3D density, so
each atom gets rho_3d = rho pi r^2 / (4/3 pi r^3) = 3 rho / (4 r), which gives the same mass."""
import argparse
import csv


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("csv")
    ap.add_argument("--box", nargs=4, type=float, required=True, metavar=("XLO", "XHI", "YLO", "YHI"))
    ap.add_argument("--density", type=float, default=2650.0)
    ap.add_argument("-o", "--output", required=True)
    a = ap.parse_args()
    with open(a.csv) as f:
        rows = [(float(r["x"]), float(r["y"]), float(r["r"])) for r in csv.DictReader(f)]
    xlo, xhi, ylo, yhi = a.box
    with open(a.output, "w") as out:
        out.write(f"mhdem packing {a.csv}\n\n{len(rows)} atoms\n1 atom types\n\n")
        out.write(f"{xlo!r} {xhi!r} xlo xhi\n{ylo!r} {yhi!r} ylo yhi\n-0.5 0.5 zlo zhi\n\nAtoms # sphere\n\n")
        for k, (x, y, r) in enumerate(rows, start=1):
            out.write(f"{k} 1 {2.0 * r!r} {3.0 * a.density / (4.0 * r)!r} {x!r} {y!r} 0.0\n")


if __name__ == "__main__":
    main()
