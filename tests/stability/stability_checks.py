"""Checks shared by the stability tests: read an mhdem result and verify that it stayed finite,
calm and inside its walls, kept its disks, and (with the energy recorder) closed its energy
balance. Each check returns a dict of measured numbers and raises AssertionError on failure."""
import h5py
import numpy as np

V_REF = 1.0  # m/s: 10x the UCM compaction wall speed, 20x the servo speed cap (KE bound)
MAX_WALL_OVERLAP = 0.25  # of r: a disk pressed further into a wall counts as escaped


def snapshots(f):
    g = f["snapshots"]
    return [g[str(k)] for k in range(int(g.attrs["count"]))]


def _float_datasets(group, skip=()):
    out = []

    def visit(name, obj):
        if isinstance(obj, h5py.Dataset) and obj.dtype.kind == "f" and \
                not any(part in skip for part in name.split("/")):
            out.append((name, obj))
    group.visititems(visit)
    return out


def check_finite(f):
    """No NaN or Inf in any series or snapshot dataset (apr cells without contacts are NaN by
    definition and skipped)."""
    n = 0
    for where in ("series", "snapshots"):
        for name, d in _float_datasets(f[where], skip=("apr",)):
            v = d[()]
            bad = ~np.isfinite(v)
            assert not bad.any(), f"/{where}/{name}: {int(bad.sum())} non-finite values"
            n += v.size
    for s in snapshots(f):
        for key in ("time", "axial_strain", "q"):
            if key in s.attrs:
                assert np.isfinite(s.attrs[key]), f"{s.name}@{key} = {s.attrs[key]}"
    return {"finite_values": n}


def total_mass(f):
    s = snapshots(f)[0]
    r = s["particles/r"][()]
    cfg = f["config"].asstr()[()]
    import yaml
    c = yaml.safe_load(cfg)
    rho = c.get("materials", {}).get("particle", {}).get("density", 2650.0)
    lz = c.get("thickness", 1.0)
    return float(np.sum(rho * np.pi * r * r * lz))


def check_kinetic(f, v_ref=V_REF):
    """Kinetic energy stays below that of every disk moving at v_ref (an instability grows it by
    many orders of magnitude within a few hundred steps)."""
    ke = f["series/kinetic_energy"][()]
    bound = 0.5 * total_mass(f) * v_ref ** 2
    peak = float(np.max(ke))
    assert peak <= bound, f"kinetic energy peaked at {peak:.4g} J > bound {bound:.4g} J"
    return {"ke_max_J": peak, "ke_bound_J": bound, "ke_margin": bound / max(peak, 1e-300)}


def check_inside(f):
    """Every disk centre inside the walls and no disk pressed into a wall by more than
    MAX_WALL_OVERLAP r, in every snapshot."""
    worst = -np.inf
    snaps = snapshots(f)
    for s in snaps:
        left, right, bottom, top = s["walls/position"][()]
        x, y, r = (s["particles"][k][()] for k in ("x", "y", "r"))
        inside = (x > left) & (x < right) & (y > bottom) & (y < top)
        assert inside.all(), f"{s.name}: {int((~inside).sum())} disk centres outside the walls"
        overlap = np.max(np.stack([left - (x - r), (x + r) - right, bottom - (y - r),
                                   (y + r) - top]) / r)
        worst = max(worst, float(overlap))
        assert overlap <= MAX_WALL_OVERLAP, f"{s.name}: a disk is {overlap:.3f} r into a wall"
    return {"snapshots": len(snaps), "max_wall_overlap_over_r": worst}


def check_count(f):
    """The same disks (ids) in every snapshot."""
    snaps = snapshots(f)
    ids0 = np.sort(snaps[0]["particles/id"][()])
    for s in snaps[1:]:
        ids = np.sort(s["particles/id"][()])
        assert ids.shape == ids0.shape and np.array_equal(ids, ids0), \
            f"{s.name}: {ids.size} disks, expected the {ids0.size} of {snaps[0].name}"
    return {"disks": int(ids0.size)}


def check_all(path, v_ref=V_REF):
    with h5py.File(path, "r") as f:
        out = {}
        for check in (check_finite, check_count, check_inside):
            out.update(check(f))
        out.update(check_kinetic(f, v_ref))
        s = f["series"]
        out["rows"] = int(s["time"].shape[0])
        out["steps"] = int(f["summary"].attrs["steps"])
        dt = s["time_step"][()]
        out["dt_min_s"] = float(np.min(dt[dt > 0])) if (dt > 0).any() else float("nan")
        out["wall_s"] = float(f["summary"].attrs.get("wall_s", float("nan")))
    return out


ENERGY_TERMS = ("energy_dashpot_normal", "energy_dashpot_tangential", "energy_dashpot_rolling",
                "energy_local_damping", "energy_slip", "energy_bond_breakage", "energy_contact_kinks")
WORK_TERMS = ("boundary_work", "fluid_work")


def energy_balance(path, tolerance=0.01):
    """boundary work + fluid work = delta(elastic + kinetic) + dissipated + released, within
    `tolerance` of the largest energy flow (|work| in, |stored-energy change|, dissipated; for a
    closed system with neither work nor dissipation, the stored energy), at every recorded row. The dissipated and released
    terms are every cumulative series named energy_* (the six of docs/output-schema.md, and any
    the recorder adds). Fails when the energy series are absent (the recorder has not landed)."""
    with h5py.File(path, "r") as f:
        s = f["series"]
        missing = [n for n in ENERGY_TERMS + WORK_TERMS if n not in s]
        assert not missing, (f"{path}: no energy series {', '.join(missing)} (outputs.record: "
                             f"[energy] not recorded: the energy recorder is missing)")
        terms = sorted(n for n in s if n.startswith("energy_"))
        dissipated = sum(s[n][()] for n in terms)
        work = s["boundary_work"][()] + s["fluid_work"][()]
        stored = s["elastic_energy"][()] + s["kinetic_energy"][()]
        residual = work - (stored - stored[0]) - dissipated
        # The energy that flows: work in, stored-energy change, dissipated. A closed system (no
        # work, nothing dissipated: undamped_elastic) has only its stored energy to compare with.
        flows = max(float(np.max(np.abs(s["boundary_work"][()]) + np.abs(s["fluid_work"][()]))),
                    float(np.max(np.abs(stored - stored[0]))), float(np.max(np.abs(dissipated))))
        # energy_contact_kinks is the integrator's own work at contact kinks, not a physical
        # flow: a system with no work and nothing else dissipated is still closed.
        physical = [n for n in terms if n != "energy_contact_kinks"]
        closed = not np.any(work) and not any(np.any(s[n][()]) for n in physical)
        scale = max(float(np.max(np.abs(stored))) if closed else flows, 1e-300)
        worst = float(np.max(np.abs(residual)))
        detail = {n: float(s[n][-1]) for n in terms + list(WORK_TERMS)}
        assert worst <= tolerance * scale, (
            f"energy balance off by {worst:.4g} J = {worst / scale:.3%} of {scale:.4g} J "
            f"(tolerance {tolerance:.0%}); final terms {detail}")
        return {"energy_residual_fraction": worst / scale, "energy_scale_J": scale, **detail}
