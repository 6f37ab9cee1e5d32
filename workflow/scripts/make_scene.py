#!/usr/bin/python3
"""Build one run's scene YAML from the templates, configs/series/study.yaml and the profile.

usage: make_scene.py KIND OUT.yaml --study STUDY.yaml --profile PROFILE.yaml [options]
KIND: specimen | sand_consolidate | sand_monotonic | sand_cyclic | mhbs_monotonic | mhbs_cyclic
      | material
options: --source H5 (snapshot source: the end of its last stage), --qf-from H5, --T K, --S frac,
         --sigma MPa, --record a,b (outputs.record, schema v2), --name NAME
numerical knobs (the accuracy_cost sweep, docs/accuracy.md; default: the profile's / study's):
         --particles N, --time-scale X (the shear stage's), --safety X (time_step.safety; default
         the profile's),
         --fluid lumped|gridNXxNY (fluid.mode and grid cells), --coupling N, --cycles N,
         --q-cyc-fraction F
The physics stays in the engine: this only writes keys of docs/configs.md."""
import argparse
import copy
import os
import sys

import h5py
import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import mhlib  # noqa: E402
TEMPLATES = os.path.join(HERE, "..", "templates")


def load(path):
    return mhlib.load_yaml(path)


def fill(node, values):
    """Replace ALL_CAPS placeholder strings in a template tree."""
    if isinstance(node, dict):
        return {k: fill(v, values) for k, v in node.items()}
    if isinstance(node, list):
        return [fill(v, values) for v in node]
    if isinstance(node, str) and node.isupper() and node in values:
        return values[node]
    if isinstance(node, str) and node.isupper() and node.replace("_", "").isalpha():
        raise SystemExit(f"make_scene: template placeholder {node} has no value")
    return node


def snapshot_source(path):
    """particles + walls of the last snapshot of an earlier result (absolute paths)."""
    path = os.path.abspath(path)
    with h5py.File(path, "r") as f:
        snaps = f["snapshots"]
        last = int(snaps.attrs["count"]) - 1
        left, right, bottom, top = (float(v) for v in snaps[str(last)]["walls/position"][()])
    return ({"source": "snapshot", "file": path, "snapshot": last},
            {"x_min": left, "x_max": right, "y_min": bottom, "y_max": top})


def fluid_block(study_fluid, model, coupling):
    """The study's fluid block, with the sweep's fluid model (lumped | gridNXxNY) and coupling."""
    fluid = dict(study_fluid)
    if model == "lumped":
        fluid["mode"] = "lumped"
        fluid.pop("grid", None)
    elif model:
        if not model.startswith("grid") or "x" not in model:
            raise SystemExit(f"make_scene: --fluid: expected lumped or gridNXxNY, got {model}")
        nx, ny = (int(v) for v in model[4:].split("x"))
        fluid.update(mode="grid", grid={"cells": {"x": nx, "y": ny}})
    if coupling:
        fluid["coupling_interval"] = coupling
    return fluid


def main(argv):
    ap = argparse.ArgumentParser()
    ap.add_argument("kind")
    ap.add_argument("out")
    ap.add_argument("--study", required=True)
    ap.add_argument("--profile", required=True)
    ap.add_argument("--source")
    ap.add_argument("--qf-from")
    ap.add_argument("--T", type=float)
    ap.add_argument("--S", type=float)
    ap.add_argument("--sigma", type=float, help="sigma'_c [MPa]")
    ap.add_argument("--record", default="")
    ap.add_argument("--name")
    ap.add_argument("--particles", type=int)
    ap.add_argument("--time-scale", type=float)
    ap.add_argument("--safety", type=float)
    ap.add_argument("--fluid")
    ap.add_argument("--coupling", type=int)
    ap.add_argument("--cycles", type=int)
    ap.add_argument("--q-cyc-fraction", type=float)
    a = ap.parse_args(argv)
    study, prof = load(a.study), load(a.profile)
    stages_t = load(os.path.join(TEMPLATES, "stages.yaml"))
    scene = load(os.path.join(TEMPLATES, "base.yaml"))
    sp = study["specimen"]
    ld = study["loading"]
    values = {
        "UCM": sp["ucm"], "GENERATION_FRICTION": sp["generation_friction"],
        "DAMPING": sp["preparation_damping"], "MAX_PREP": prof["max_steps"]["preparation"],
        "MAX_SHEAR": prof["max_steps"]["shear"], "STRAIN_RATE": ld["strain_rate"],
        "Q_CYC_FRACTION": a.q_cyc_fraction if a.q_cyc_fraction is not None else ld["q_cyc_fraction"], "LIQ_STRAIN": ld["liquefaction_strain"],
        "LIQ_P_RATIO": ld["liquefaction_p_ratio"], "DRAINAGE": ld["monotonic_drainage"],
        "MAX_STRAIN": prof["monotonic_max_strain"],
        "BONDING": dict(study["bonding"], saturation=a.S) if a.S is not None else None,
    }
    stress = a.sigma * 1e6 if a.sigma is not None else None

    def stage(kind, **extra):
        v = dict(values, **{k.upper(): x for k, x in extra.items()})
        return fill(copy.deepcopy(stages_t[kind]), v)

    scene["name"] = a.name or os.path.splitext(os.path.basename(a.out))[0]
    scene["seed"] = prof["seed"]
    scene["materials"] = study["materials"]
    scene["damping"] = study["damping"]
    scene["fluid"] = fluid_block(study["fluid"], a.fluid, a.coupling)
    scene["time_step"] = {"mode": "auto",
                          "safety": a.safety if a.safety is not None else prof["safety"]}
    bonded = a.kind.startswith("mhbs") or a.kind == "material"
    if bonded:
        scene["effects"] = scene["effects"][:3] + ["bonds"] + scene["effects"][3:]
        scene["mh"] = dict(study["mh"], temperature=a.T)
    if a.kind in ("specimen", "material"):
        scene["particles"] = {"source": "generate", "count": a.particles or prof["particles"],
                              "diameter": sp["diameter"]}
    else:
        scene["particles"], scene["walls"] = snapshot_source(a.source)
    act = sp["activation_stress"]
    every = prof["series_every"]
    if a.kind == "specimen":
        st = [stage("generate"), stage("consolidate", name="consolidate_activation", stress=act)]
        scene["outputs"] = {"series_every": every["preparation"]}
    elif a.kind == "material":
        # A valid bonded scene for mhdem-material (which only reads its mh block).
        st = [stage("generate"), stage("activate")]
    elif a.kind == "sand_consolidate":
        st = [stage("consolidate", name="consolidate", stress=stress)]
        scene["outputs"] = {"series_every": every["preparation"]}
    elif a.kind in ("sand_monotonic", "mhbs_monotonic", "sand_cyclic", "mhbs_cyclic"):
        st = []
        if a.kind.startswith("mhbs"):
            st += [stage("consolidate", name="settle_activation", stress=act), stage("activate"),
                   stage("consolidate", name="consolidate", stress=stress)]
        else:
            st += [stage("consolidate", name="settle", stress=stress)]
        if a.kind.endswith("monotonic"):
            st.append(stage("monotonic", stress=stress,
                            time_scale=a.time_scale or prof["time_scale"]["monotonic"]))
            scene["outputs"] = {"series_every": every["monotonic"]}
        else:
            cycles = a.cycles or prof["cycles"]["mhbs" if a.kind.startswith("mhbs") else "sand"]
            st.append(stage("cyclic", stress=stress,
                            time_scale=a.time_scale or prof["time_scale"]["cyclic"],
                            q_f_from=os.path.abspath(a.qf_from), cycles=cycles))
            scene["outputs"] = {"series_every": every["cyclic"]}
    else:
        raise SystemExit(f"make_scene: unknown kind {a.kind}")
    scene["stages"] = st
    if a.record:
        scene.setdefault("outputs", {})["record"] = a.record.split(",")
    os.makedirs(os.path.dirname(os.path.abspath(a.out)), exist_ok=True)
    with open(a.out, "w") as f:
        f.write(f"# generated by workflow/scripts/make_scene.py {a.kind} (profile {prof['name']})\n")
        yaml.safe_dump(scene, f, sort_keys=False, default_flow_style=None, width=100)


if __name__ == "__main__":
    main(sys.argv[1:])
