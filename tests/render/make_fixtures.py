#!/usr/bin/python3
"""Small synthetic mhdem result files for the renderer tests (schema: docs/output-schema.md and the
schema-v2 additions force_chains / fabric / apr / named moments).

usage: /usr/bin/python3 make_fixtures.py OUTDIR [--bench]   (--bench: only bench.h5, 6000 disks)

Writes:
  basic.h5        6 x 10 disks, snapshots start,O,A,B,C,end; a fluid grid; bonds; one tensile bonded
                  contact; /bond_breaks; summary conditions. Snapshot A also has the v2 groups
                  force_chains, fabric and apr (the others make the renderer compute them).
  compression.h5  same disks, every contact in compression, no fluid grid, no bonds, no v2 groups
  iso.h5          contacts with normals evenly spread over [0, pi) (isotropic fabric)
  vertical.h5     contacts with normals near the vertical (fabric tensor F_yy > F_xx)
  golden.h5       a tiny 3 x 4 scene for the golden-image test
  not_mhdem.h5    an HDF5 file without /@format
  not_hdf5.h5     a text file
Deterministic: a fixed seed, so the golden image is stable.
"""
import os
import sys

import h5py
import numpy as np

STR = h5py.string_dtype("utf-8")


def put(g, name, data, unit="1", dtype=None):
    d = g.create_dataset(name, data=np.asarray(data, dtype=dtype))
    d.attrs.create("unit", unit, dtype=STR)
    return d


def new_file(path, name="synthetic_run", thickness=0.002, summary=None):
    f = h5py.File(path, "w", track_order=True)
    f.attrs.create("format", "mhdem-result", dtype=STR)
    f.attrs.create("format_version", 1, dtype="int32")
    cfg = f"name: {name}\ndomain: {{thickness: {thickness}}}\nmaterial:\n  temperature: 283.0\n"
    f.create_dataset("config", data=cfg, dtype=STR)
    s = f.create_group("summary", track_order=True)
    for k, v in (summary or {}).items():
        s.attrs[k] = float(v)
    f.create_group("snapshots", track_order=True).attrs["count"] = np.int64(0)
    return f


def lattice(nx, ny, r):
    xs, ys = np.meshgrid(np.arange(nx), np.arange(ny))
    x = (xs.ravel() * 2 + 1) * r
    y = (ys.ravel() * 2 + 1) * r
    return x, y


def write_snapshot(f, label, time, parts, contacts, walls, fluid=None, bonds=None, extra=None,
                   strain=0.0, q=0.0):
    snaps = f["snapshots"]
    k = int(snaps.attrs["count"])
    g = snaps.create_group(str(k))
    g.attrs.create("label", label, dtype=STR)
    g.attrs.create("stage", "cyclic", dtype=STR)
    g.attrs["time"] = float(time)
    g.attrs["step"] = np.int64(k * 100)
    g.attrs["axial_strain"] = float(strain)
    g.attrs["q"] = float(q)
    p = g.create_group("particles")
    n = len(parts["x"])
    put(p, "id", np.arange(n), dtype="int64")
    for key, unit in (("x", "m"), ("y", "m"), ("r", "m"), ("vx", "m/s"), ("vy", "m/s"),
                      ("omega", "rad/s"), ("fx", "N"), ("fy", "N"), ("torque", "N*m")):
        put(p, key, parts.get(key, np.zeros(n)), unit, "float64")
    c = g.create_group("contacts")
    m = len(contacts["i"])
    put(c, "i", contacts["i"], dtype="int64")
    put(c, "j", contacts["j"], dtype="int64")
    for key, unit in (("fn", "N"), ("fs", "N"), ("moment", "N*m"), ("overlap", "m"),
                      ("nx", "1"), ("ny", "1")):
        put(c, key, contacts.get(key, np.zeros(m)), unit, "float64")
    put(c, "bonded", contacts.get("bonded", np.zeros(m)), dtype="int8")
    b = g.create_group("bonds")
    bonds = bonds or {"i": [], "j": [], "fn": []}
    nb = len(bonds["i"])
    put(b, "i", bonds["i"], dtype="int64")
    put(b, "j", bonds["j"], dtype="int64")
    for key in ("fn", "fs", "moment", "width", "thickness", "normal_strain_rate",
                "shear_strain_rate"):
        put(b, key, bonds.get(key, np.zeros(nb)), "1", "float64")
    w = g.create_group("walls")
    w.attrs.create("order", "left,right,bottom,top", dtype=STR)
    put(w, "position", walls, "m", "float64")
    put(w, "velocity", np.zeros(4), "m/s", "float64")
    put(w, "force", np.ones(4), "N", "float64")
    if fluid is not None:
        fl = g.create_group("fluid")
        fny, fnx = fluid["pressure"].shape
        fl.attrs["nx"] = np.int64(fnx)
        fl.attrs["ny"] = np.int64(fny)
        put(fl, "pressure", fluid["pressure"], "Pa", "float64")
        put(fl, "porosity", fluid["porosity"], "1", "float64")
    if extra:
        extra(g)
    snaps.attrs["count"] = np.int64(k + 1)
    return g


def neighbour_contacts(nx, ny, x, y, rng, tension_at=None, bonded_every=0):
    ii, jj, nxs, nys = [], [], [], []
    for a in range(nx * ny):
        ax, ay = a % nx, a // nx
        if ax + 1 < nx:
            ii.append(a); jj.append(a + 1); nxs.append(1.0); nys.append(0.0)
        if ay + 1 < ny:
            ii.append(a); jj.append(a + nx); nxs.append(0.0); nys.append(1.0)
    m = len(ii)
    fn = rng.uniform(5.0, 100.0, m)
    # vertical contacts carry more (a loaded column)
    fn[np.array(nys) > 0.5] *= 2.0
    bonded = np.zeros(m, dtype=np.int8)
    if bonded_every:
        bonded[::bonded_every] = 1
    if tension_at is not None:
        fn[tension_at] = -80.0
        bonded[tension_at] = 1
    # wall contacts: bottom row on the bottom wall, top row on the top wall
    for a in range(nx):
        ii.append(a); jj.append(-3); nxs.append(0.0); nys.append(-1.0)
        ii.append(nx * (ny - 1) + a); jj.append(-4); nxs.append(0.0); nys.append(1.0)
    fn = np.concatenate([fn, rng.uniform(50.0, 150.0, 2 * nx)])
    bonded = np.concatenate([bonded, np.zeros(2 * nx, dtype=np.int8)])
    m = len(ii)
    return {"i": np.array(ii), "j": np.array(jj), "fn": fn, "fs": rng.uniform(-5, 5, m),
            "nx": np.array(nxs), "ny": np.array(nys), "bonded": bonded,
            "overlap": np.full(m, 1e-6)}


def v2_groups(x, y, contacts, walls, nx_cells, ny_cells, rng):
    def extra(g):
        fc = g.create_group("force_chains")
        sel = contacts["fn"] != 0
        i, j = contacts["i"][sel], contacts["j"][sel]
        xi, yi = x[i], y[i]
        xj = np.where(j >= 0, x[np.maximum(j, 0)], xi)
        yj = np.where(j >= 0, y[np.maximum(j, 0)], np.where(j == -3, walls[2], walls[3]))
        put(fc, "i", i, dtype="int64")
        put(fc, "j", j, dtype="int64")
        for key, v in (("xi", xi), ("yi", yi), ("xj", xj), ("yj", yj)):
            put(fc, key, v, "m", "float64")
        put(fc, "fn", contacts["fn"][sel], "N", "float64")
        put(fc, "fs", contacts["fs"][sel], "N", "float64")
        put(fc, "bonded", contacts["bonded"][sel], dtype="int8")
        fab = g.create_group("fabric")
        bins = 18
        fab.attrs["bins"] = np.int64(bins)
        for s in ("all", "force", "bonded"):
            d = contacts["j"] >= 0
            if s == "bonded":
                d &= contacts["bonded"] == 1
            nxv, nyv = contacts["nx"][d], contacts["ny"][d]
            th = np.mod(np.arctan2(nyv, nxv), np.pi)
            counts = np.histogram(th, bins=bins, range=(0, np.pi))[0].astype(float)
            n = max(len(nxv), 1)
            t = np.array([[np.sum(nxv * nxv), np.sum(nxv * nyv)],
                          [np.sum(nxv * nyv), np.sum(nyv * nyv)]]) / n
            ev, evec = np.linalg.eigh(t)
            sg = fab.create_group(s)
            put(sg, "counts", counts, "1", "float64")
            put(sg, "tensor", t, "1", "float64")
            put(sg, "anisotropy", 2 * (ev[1] - ev[0]), "1", "float64")
            put(sg, "principal_direction",
                float(np.mod(np.arctan2(evec[1, 1], evec[0, 1]), np.pi)), "rad", "float64")
        apr = g.create_group("apr")
        apr.attrs["nx"] = np.int64(nx_cells)
        apr.attrs["ny"] = np.int64(ny_cells)
        rate = rng.uniform(-2, 2, (ny_cells, nx_cells))
        rate[0, 0] = np.nan
        put(apr, "rate", rate, "rad/s", "float64")
        put(apr, "count", np.ones((ny_cells, nx_cells)), "1", "float64")
        put(apr, "spin", rng.uniform(-1, 1, (ny_cells, nx_cells)), "rad/s", "float64")
    return extra


def basic(path, tension, fluid, v2, name):
    rng = np.random.default_rng(7)
    nx, ny, r = 6, 10, 1.0e-3
    x0, y0 = lattice(nx, ny, r)
    walls = np.array([0.0, 2 * nx * r, 0.0, 2 * ny * r])
    summary = {"temperature_K": 283.0, "saturation_mh_target": 0.25, "confining_stress": 1.0e6,
               "q_cyc": 4.0e5, "steps": 600} if tension else {"confining_stress": 1.0e6}
    f = new_file(path, name=name, summary=summary)
    labels = ["start", "O", "A", "B", "C", "end"]
    for k, label in enumerate(labels):
        x = x0 + rng.normal(0, 0.02 * r, x0.size) + k * 0.01 * r
        y = y0 + rng.normal(0, 0.02 * r, y0.size) - k * 0.02 * r * (y0 / walls[3])
        parts = {"x": x, "y": y, "r": np.full(x.size, r), "omega": rng.normal(0, 1.0, x.size),
                 "vx": rng.normal(0, 1e-3, x.size), "vy": rng.normal(0, 1e-3, x.size)}
        contacts = neighbour_contacts(nx, ny, x, y, rng, tension_at=3 if tension else None,
                                      bonded_every=4 if tension else 0)
        fl = None
        if fluid:
            p = 1.0e7 + rng.uniform(0, 2e5, (5, 3)) + k * 1e5
            fl = {"pressure": p, "porosity": rng.uniform(0.1, 0.3, (5, 3))}
        bonds = None
        if tension:
            sel = np.flatnonzero(contacts["bonded"] == 1)
            bonds = {"i": contacts["i"][sel], "j": contacts["j"][sel], "fn": contacts["fn"][sel]}
        extra = v2_groups(x, y, contacts, walls, 3, 5, rng) if (v2 and label == "A") else None
        write_snapshot(f, label, 0.1 * k, parts, contacts, walls, fluid=fl, bonds=bonds,
                       extra=extra, strain=0.001 * k, q=[0, 0, 4e5, -4e5, 4e5, 0][k])
    if tension:
        bb = f.create_group("bond_breaks", track_order=True)
        cols = {"id_i": [5, 20, 33], "id_j": [6, 26, 39], "type": [1, 3, 2],
                "x": [11e-3, 5e-3, 8e-3], "y": [1e-3, 7e-3, 11e-3], "time": [0.05, 0.25, 0.45],
                "step": [5, 25, 45], "normal_force": [-1, 2, 3], "shear_force": [0, 0, 0],
                "moment": [0, 0, 0]}
        for k, v in cols.items():
            put(bb, k, np.array(v, dtype=float), "1", "float64")
        bb.attrs.create("columns", ",".join(cols), dtype=STR)
        bb.attrs["rows"] = np.int64(3)
    f.close()


def rose(path, angles):
    f = new_file(path, name=os.path.basename(path)[:-3])
    nx, ny, r = 2, 1, 1.0e-3
    x, y = lattice(nx, ny, r)
    walls = np.array([0.0, 4 * r, 0.0, 2 * r])
    m = len(angles)
    contacts = {"i": np.zeros(m, dtype=int), "j": np.ones(m, dtype=int), "fn": np.ones(m),
                "nx": np.cos(angles), "ny": np.sin(angles)}
    parts = {"x": x, "y": y, "r": np.full(2, r)}
    write_snapshot(f, "end", 1.0, parts, contacts, walls)
    f.close()


def golden(path):
    rng = np.random.default_rng(3)
    nx, ny, r = 3, 4, 1.0e-3
    x, y = lattice(nx, ny, r)
    walls = np.array([0.0, 2 * nx * r, 0.0, 2 * ny * r])
    f = new_file(path, name="golden", summary={"confining_stress": 2.0e5, "q_cyc": 5.0e4})
    contacts = neighbour_contacts(nx, ny, x, y, rng, tension_at=2, bonded_every=3)
    parts = {"x": x, "y": y, "r": np.full(x.size, r), "omega": np.linspace(-1, 1, x.size)}
    write_snapshot(f, "A", 0.5, parts, contacts, walls, strain=0.004, q=5e4)
    f.close()


def bench(path):
    """6000 disks (60 x 100) and about 12000 contacts: the issue's performance case."""
    rng = np.random.default_rng(5)
    nx, ny, r = 60, 100, 1.0e-4
    x, y = lattice(nx, ny, r)
    walls = np.array([0.0, 2 * nx * r, 0.0, 2 * ny * r])
    f = new_file(path, name="bench", summary={"confining_stress": 1.0e6, "q_cyc": 4.0e5})
    contacts = neighbour_contacts(nx, ny, x, y, rng, tension_at=7, bonded_every=5)
    parts = {"x": x, "y": y, "r": np.full(x.size, r), "omega": rng.normal(0, 1, x.size)}
    write_snapshot(f, "A", 1.0, parts, contacts, walls, strain=0.01, q=4e5)
    f.close()


def main():
    out = sys.argv[1]
    os.makedirs(out, exist_ok=True)
    if "--bench" in sys.argv[2:]:
        bench(os.path.join(out, "bench.h5"))
        return
    basic(os.path.join(out, "basic.h5"), tension=True, fluid=True, v2=True, name="synthetic_mhbs")
    basic(os.path.join(out, "compression.h5"), tension=False, fluid=False, v2=False,
          name="synthetic_sand")
    rose(os.path.join(out, "iso.h5"), (np.arange(36 * 5) + 0.5) * np.pi / (36 * 5))
    rng = np.random.default_rng(11)
    rose(os.path.join(out, "vertical.h5"), np.pi / 2 + rng.normal(0, 0.25, 300))
    golden(os.path.join(out, "golden.h5"))
    with h5py.File(os.path.join(out, "not_mhdem.h5"), "w") as f:
        f.create_dataset("x", data=np.zeros(3))
    with open(os.path.join(out, "not_hdf5.h5"), "w") as f:
        f.write("just text\n")


if __name__ == "__main__":
    main()
