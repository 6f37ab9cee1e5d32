"""Readers shared by the workflow scripts: one mhdem result (docs/output-schema.md, plus the
schema-v2 additions when present) -> the numbers the figures and tables need. No physics here:
every quantity is read from the engine's output; where a schema-v2 dataset is absent the same
definition is applied to the schema-v1 series (documented per function)."""
import math

import h5py
import numpy as np
import yaml

MOMENTS = ("O", "A", "B", "C", "D")


class Run:
    def __init__(self, path):
        self.path = path
        with h5py.File(path, "r") as f:
            self.config = yaml.load(f["config"].asstr()[()], Loader=_Loader)
            self.summary = {k: float(v) for k, v in f["summary"].attrs.items()}
            s = f["series"]
            self.series = {k: s[k][()] for k in s.keys()}
            self.tables = {}
            for name in ("cycles", "bond_breaks"):
                if name in f:
                    g = f[name]
                    cols = g.attrs["columns"]
                    cols = cols.decode() if isinstance(cols, bytes) else cols
                    self.tables[name] = {c: g[c][()] for c in cols.split(",") if c}
            self.snapshots = []
            snaps = f["snapshots"]
            for k in range(int(snaps.attrs["count"])):
                a = snaps[str(k)].attrs
                lab = a["label"]
                self.snapshots.append({"index": k, "label": lab.decode() if isinstance(lab, bytes) else lab,
                                       "stage": a["stage"], "time": float(a["time"])})
        self.stages = self.config["stages"]

    # --- stages
    def stage_index(self, kind):
        idx = [i for i, st in enumerate(self.stages) if st.get("kind") == kind]
        return idx[-1] if idx else None

    def stage_series(self, kind, names):
        i = self.stage_index(kind)
        keep = self.series["stage"] == i
        return {n: self.series[n][keep] for n in names}

    def time_scale(self, kind):
        if "time_scale" in self.summary:
            return self.summary["time_scale"]
        i = self.stage_index(kind)
        return float(self.stages[i].get("time_scale", 1.0)) if i is not None else float("nan")

    # --- conditions
    @property
    def temperature(self):
        mh = self.config.get("mh")
        return float(mh["temperature"]) if mh else float("nan")

    @property
    def saturation(self):
        for st in self.stages:
            if st.get("kind") == "activate_bonds":
                return float(st["bonding"]["saturation"])
        return float("nan")

    @property
    def sigma_c(self):
        cons = [st for st in self.stages if st.get("kind") == "consolidate"]
        return float(cons[-1]["stress"]) if cons else float("nan")

    # --- cycles
    def _cycles_used(self, first):
        c = self.tables.get("cycles")
        if c is None or len(c["cycle"]) == 0:
            return None, None
        use = c["cycle"] >= first
        if not use.any():
            use = np.ones_like(use, dtype=bool)
        return c, use

    def cycle_means(self, first):
        """E_d, lambda_d: mean over the cycles numbered >= first (all cycles if fewer)."""
        c, use = self._cycles_used(first)
        if c is None:
            return float("nan"), float("nan"), 0
        return float(np.mean(c["E_d"][use])), float(np.mean(c["lambda_d"][use])), int(use.sum())

    def dashpot_share(self, first):
        """The dashpots' share of the energy dissipated over the same cycles as cycle_means
        (sum of W_dashpot / sum of W_dissipated, /cycles with record: energy; physics.md §7.3:
        the part of lambda_d that scales with the loading rate). NaN without those columns."""
        c, use = self._cycles_used(first)
        if c is None or "W_dashpot" not in c:
            return float("nan")
        total = float(np.sum(c["W_dissipated"][use]))
        return float(np.sum(c["W_dashpot"][use])) / total if total > 0.0 else float("nan")

    def bond_rates(self):
        """Mean bond strain rates during the shear stage, in %/min of physical time: the schema-v2
        summary attributes if written, else the same definition ((max + min)/2 of the
        bond_*_strain_rate series over the cyclic stage, x 6000 / time_scale)."""
        out = {}
        for part in ("normal", "shear"):
            key = f"bond_{part}_strain_rate_shearing_percent_per_min"
            if key in self.summary:
                out[part] = self.summary[key]
                continue
            s = self.stage_series("cyclic", [f"bond_{part}_strain_rate"])[f"bond_{part}_strain_rate"]
            if len(s) == 0:
                out[part] = float("nan")
                continue
            out[part] = 0.5 * (s.max() + s.min()) * 6000.0 / self.time_scale("cyclic")
        return out

    def moments(self):
        """Times of O, A, B, C, D: the named snapshots (schema v2) or, from the cycle table,
        O = cyclic stage start, A = first +q_cyc reversal (start of cycle 1), B = the q minimum of
        cycle 1, C = start of the last cycle, D = stage end."""
        named = {s["label"]: s for s in self.snapshots if s["label"] in MOMENTS}
        if len(named) >= 4:
            return {k: v["time"] for k, v in named.items()}, True
        s = self.stage_series("cyclic", ["time", "q"])
        c = self.tables.get("cycles", {})
        t = {"O": float(s["time"][0]), "D": float(s["time"][-1])}
        if len(c.get("cycle", [])):
            t["A"] = float(c["start_time"][0])
            w = (s["time"] >= c["start_time"][0]) & (s["time"] <= c["end_time"][0])
            t["B"] = float(s["time"][w][np.argmin(s["q"][w])])
            t["C"] = float(c["start_time"][-1])
        return t, False

    def snapshot_at(self, label):
        for s in self.snapshots:
            if s["label"] == label:
                return s["index"]
        return None


def finite(x):
    return x is not None and isinstance(x, (int, float)) and math.isfinite(x)


def fmt(x, digits=4):
    return "" if not finite(x) else f"{x:.{digits}g}"


class _Loader(yaml.SafeLoader):
    """PyYAML follows YAML 1.1, where 6.0e8 (no exponent sign) is a string; the scene files
    (and YAML 1.2, yaml-cpp) read it as a number. This loader does too."""


_Loader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    __import__("re").compile(r"""^(?:[-+]?(?:[0-9][0-9_]*)\.[0-9_]*(?:[eE][-+]?[0-9]+)?
        |[-+]?(?:[0-9][0-9_]*)(?:[eE][-+]?[0-9]+)
        |\.[0-9_]+(?:[eE][-+]?[0-9]+)?
        |[-+]?\.(?:inf|Inf|INF)|\.(?:nan|NaN|NAN))$""", __import__("re").X),
    list("-+0123456789."))


def load_yaml(path):
    with open(path) as f:
        return yaml.load(f, Loader=_Loader)
