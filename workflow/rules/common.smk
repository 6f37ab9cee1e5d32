# Configuration, paths and helpers shared by the rules.
import itertools

import yaml


sys.path.insert(0, os.path.join(workflow.basedir, "scripts"))
import mhlib  # noqa: E402  (its YAML loader reads 6.0e8 as a number, like the engine)


def _load(path):
    return mhlib.load_yaml(path)


PROFILE = config["profile"]
_profile_path = os.path.join(ROOT, "configs", "profiles", f"{PROFILE}.yaml")
if not os.path.exists(_profile_path):
    raise ValueError(f"profile {PROFILE!r}: expected configs/profiles/{PROFILE}.yaml, got no such file")
config["settings"] = _load(_profile_path)
config["study"] = _load(os.path.join(ROOT, "configs", "series", "study.yaml"))
config["series_defs"] = {s: _load(os.path.join(ROOT, "configs", "series", f"{s}.yaml"))
                         for s in config["series"]}
validate(config, os.path.join(workflow.basedir, "schemas", "config.schema.yaml"))

SET = config["settings"]
BUILD = config["build_dir"] or os.environ.get("MHDEM_BUILD_DIR") or os.path.join(ROOT, "build")
BUILD = os.path.abspath(BUILD)
MHDEM = os.path.join(BUILD, "bin", "mhdem")
MATERIAL = os.path.join(BUILD, "bin", "mhdem-material")
VALIDATE = os.path.join(BUILD, "bin", "mhdem-validate")
RENDER = os.path.join(BUILD, "bin", "mhdem-render")
PY = sys.executable  # Debian's python3 (h5py); never the python3 on PATH (toolchain.md §3)
SCRIPTS = os.path.join(workflow.basedir, "scripts")
MAKE_SCENE = os.path.join(SCRIPTS, "make_scene.py")
STUDY = os.path.join(ROOT, "configs", "series", "study.yaml")
PROFILE_FILE = _profile_path
RES = f"results/{PROFILE}"
FIG = f"figures/{PROFILE}"
LOGS = f"{RES}/logs"
THREADS = SET["threads"]
SPECIMEN_THREADS = SET["specimen_threads"]
# The profile settings a simulation depends on (a params value, so that changing one re-runs the
# runs, while render_width, resources or validation settings do not).
RUN_SETTINGS = ";".join(f"{k}={SET[k]}" for k in ("particles", "seed", "time_scale", "safety", "cycles",
                        "monotonic_max_strain", "series_every", "max_steps"))
ENV = f"OMP_NUM_THREADS={THREADS} OMP_WAIT_POLICY=passive"


def lab(x):
    """Number -> path label: 0.1 -> '0.1', 1.0 -> '1', 0.25 (S_MH) handled by slab."""
    return f"{float(x):g}"


def slab(s):
    return f"{round(float(s) * 100, 6):g}"  # S_MH fraction -> percent label


# --- the conditions -------------------------------------------------------------------------
MHBS_SERIES = [s for s in ("T01", "T02", "T03") if s in config["series_defs"]]


def series_conditions(name):
    d = config["series_defs"][name]
    return [(lab(t), slab(s), lab(g)) for t, s, g in
            itertools.product(d["T_K"], d["S_MH"], d["sigma_c_MPa"])]


CONDITIONS = sorted({c for s in MHBS_SERIES for c in series_conditions(s)})
AMPS = ["qsand", "qmhbs"]
_sand = config["series_defs"].get("sand", {"monotonic_sigma_c_MPa": [], "cyclic_sigma_c_MPa": []})
SAND_SIGMAS = sorted({lab(g) for g in _sand["monotonic_sigma_c_MPa"]} | {c[2] for c in CONDITIONS},
                     key=float)
SAND_CYCLIC = [lab(g) for g in _sand["cyclic_sigma_c_MPa"]]
BASE = ("283", "25", "1")  # physics.md §7.4 base case
if BASE not in CONDITIONS:
    BASE = CONDITIONS[0]


def cid(c):
    return f"T{c[0]}_S{c[1]}_s{c[2]}"


def mhbs_cyclic(c, amp):
    return f"{RES}/mhbs/cyc_{cid(c)}_{amp}.h5"


def mhbs_monotonic(c):
    return f"{RES}/mhbs/mono_{cid(c)}.h5"


def sand_monotonic(sig):
    return f"{RES}/sand/mono_s{sig}.h5"


def sand_cyclic(sig):
    return f"{RES}/sand/cyc_s{sig}.h5"


def series_runs(name):
    return [mhbs_cyclic(c, a) for c in series_conditions(name) for a in AMPS]


ALL_RUNS = ([f"{RES}/specimen.h5"] + [f"{RES}/sand/consol_s{g}.h5" for g in SAND_SIGMAS]
            + [sand_monotonic(g) for g in SAND_SIGMAS] + [sand_cyclic(g) for g in SAND_CYCLIC]
            + [mhbs_monotonic(c) for c in CONDITIONS]
            + [mhbs_cyclic(c, a) for c in CONDITIONS for a in AMPS])


for _k, _run in enumerate(SET["prioritize"]):
    if f"{RES}/{_run}" not in ALL_RUNS:
        raise ValueError(f"{_profile_path}: prioritize[{_k}]: expected a run of this profile "
                         f"(a path under {RES}/, e.g. {ALL_RUNS[-1][len(RES) + 1:]}), got {_run!r}")


# --- recorders: what the figures read from the runs (docs/output-schema.md) -------------------
REC_SAND = "--record force_chains,fabric,apr,energy"
REC_MHBS = "--record force_chains,fabric,apr,bond_rates,saturation,energy"


wildcard_constraints:
    T="[0-9.]+",
    S="[0-9.]+",
    sig="[0-9.]+",
    amp="qsand|qmhbs",


def qf_source(w):
    """The monotonic result whose q_f sets the amplitude of an MHBS cyclic run."""
    if w.amp == "qsand":
        return sand_monotonic(w.sig)
    return f"{RES}/mhbs/mono_T{w.T}_S{w.S}_s{w.sig}.h5"


def series_inputs(series):
    return {"runs": series_runs(series) if series in config["series_defs"] else []}


# --- the accuracy_cost sweep (rules/accuracy.smk, docs/accuracy.md) ---------------------------
ACC = SET["accuracy"]
KNOBS = ["time_scale", "safety", "particles", "fluid", "coupling"]


def acc_run_id(v):
    return (f"n{int(v['particles'])}_ts{lab(v['time_scale'])}_sf{lab(v['safety'])}_"
            f"{v['fluid']}_c{int(v['coupling'])}")


def acc_variants():
    """[(knob, value, settings)]: the base under each knob value, the reference, and the floor
    runs (the base with its time step longer by each of accuracy.floor_perturbations)."""
    base = dict(ACC["base"])
    rows = [("base", "", base),
            ("reference", "", {k: ACC["knobs"][k][0] for k in KNOBS})]
    for k in KNOBS:
        rows += [(k, str(x), dict(base, **{k: x})) for x in ACC["knobs"][k]]
    rows += [("floor", str(p), dict(base, safety=float(base["safety"]) * (1.0 + float(p))))
             for p in ACC["floor_perturbations"]]
    return rows


for _k, _key, _v in (("safety", "safety", SET["safety"]),
                     ("time_scale", "time_scale.cyclic", SET["time_scale"]["cyclic"]),
                     ("particles", "particles", SET["particles"])):
    if float(ACC["base"][_k]) != float(_v):  # the sweep is around the profile's own settings
        raise ValueError(f"{_profile_path}: accuracy.base.{_k}: expected the profile's {_key} "
                         f"({_v}), got {ACC['base'][_k]}")
ACC_ROWS = acc_variants()
for _a, _b in itertools.combinations({repr(sorted(v.items())): v for _, _, v in ACC_ROWS}.values(), 2):
    if acc_run_id(_a) == acc_run_id(_b):  # lab() keeps 6 digits: two settings must not merge
        raise ValueError(f"accuracy: settings {_a} and {_b} give the same run id {acc_run_id(_a)}; "
                         "expected knob values that differ in their first 6 significant digits")


def acc_runs(rows):
    """The distinct run ids of sweep rows (knob, value, settings)."""
    return sorted({acc_run_id(v) for _, _, v in rows})


def acc_table(rows):
    """The rows as the table script reads them: knob|value|run;..."""
    return ";".join(f"{k}|{x}|{acc_run_id(v)}" for k, x, v in rows)


ACC_RUNS, ACC_TABLE = acc_runs(ACC_ROWS), acc_table(ACC_ROWS)
ACC_REFERENCE_RUN = acc_run_id(next(v for k, _, v in ACC_ROWS if k == "reference"))


def acc_run_threads(w):
    """accuracy.reference_threads for the reference run, the profile's threads for the others."""
    run = f"n{w.n}_ts{w.ts}_sf{w.sf}_{w.fluid}_c{w.c}"
    return int(ACC["reference_threads"]) if run == ACC_REFERENCE_RUN else THREADS


def acc_wait_policy(wildcards, threads):
    """A run on several threads has its cores to itself (Snakemake counts threads): its threads
    spin at the barriers (libgomp's default); passive waits cost a 2-thread gridded step about a
    fifth (docs/accuracy.md). One thread never waits: passive, as every other job. `threads`:
    what Snakemake gives the job (at most --cores)."""
    return "" if threads > 1 else "OMP_WAIT_POLICY=passive"
# accuracy_knobs: every row but the reference (whose run is needed only if another row has it)
ACC_KNOB_ROWS = [r for r in ACC_ROWS if r[0] != "reference"]
ACC_KNOB_RUNS, ACC_KNOB_TABLE = acc_runs(ACC_KNOB_ROWS), acc_table(ACC_KNOB_ROWS)


def acc_specimen(n):
    n = int(n)
    return f"{RES}/specimen.h5" if n == int(SET["particles"]) else f"{RES}/accuracy/specimen_n{n}.h5"
