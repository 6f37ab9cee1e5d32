# What accuracy costs in time (issue 9, docs/accuracy.md): the base case (physics.md §7.4, T =
# 283 K, S_MH = 25 %, sigma'_c = 1 MPa, undrained cyclic at the profile's accuracy.q_cyc_fraction
# of q_f,MHBS) swept one numerical knob at a time around the profile's settings, plus the
# reference (every knob at its most accurate value) and the chaos floor (the base with its time
# step changed by each of accuracy.floor_perturbations: what no knob can resolve, its scatter
# measured from several micro-states, docs/accuracy.md). Runs with identical
# settings are one run. Targets: accuracy_cost (not part of `all`: on the paper profile it is
# long) and accuracy_knobs (the same without the reference run: each knob against its own end).
wildcard_constraints:
    n="[0-9]+",
    ts="[0-9.e+]+",
    sf="[0-9.e-]+",
    fluid="lumped|grid[0-9]+x[0-9]+",
    c="[0-9]+",


rule accuracy_cost:
    """The sweep's figure and table (figures/<profile>/accuracy_cost.{png,csv})."""
    input:
        f"{FIG}/accuracy_cost.png",
        f"{FIG}/accuracy_cost.csv",


rule accuracy_knobs:
    """The sweep without its reference (figures/<profile>/accuracy_knobs.{png,csv}): each knob's
    deviation from its own most accurate point. The reference, every knob at its accurate end at
    once, is most of the paper sweep's time (docs/accuracy.md); this target needs every other run."""
    input:
        f"{FIG}/accuracy_knobs.png",
        f"{FIG}/accuracy_knobs.csv",


rule accuracy_specimen:
    """The UCM specimen at another particle count (the particles knob), as rule specimen."""
    input:
        study=STUDY,
    output:
        scene=f"{RES}/accuracy/specimen_n{{n}}.yaml",
        h5=f"{RES}/accuracy/specimen_n{{n}}.h5",
    log:
        f"{LOGS}/accuracy_specimen_n{{n}}.log",
    params:
        py=PY,
        make_scene=MAKE_SCENE,
        mhdem=MHDEM,
        profile=PROFILE_FILE,
        settings=RUN_SETTINGS,
    threads: THREADS
    # Right after the profile's specimen (priority 50, specimen.smk), beside the runs that need
    # it: the 12 000-disk specimen is the sweep's longest job (19 min on one core, paper
    # profile), started last it would run alone at the end. Before: it started first, alone,
    # while the 2-thread specimen that every other run needs waited (docs/accuracy.md).
    priority: 10
    resources:
        mem_mb=SET["resources"]["mem_mb"],
        runtime=SET["resources"]["runtime_min"],
    shell:
        "{params.py} {params.make_scene} specimen {output.scene} --study {input.study} "
        "--profile {params.profile} --particles {wildcards.n} && "
        "OMP_NUM_THREADS={threads} OMP_WAIT_POLICY=passive {params.mhdem} run {output.scene} "
        "-o {output.h5} --threads {threads} > {log} 2>&1"


rule accuracy_run:
    """One point of the sweep: the base case's undrained cyclic test with these knob values,
    timed part by part (mhdem run --timings); its amplitude is that of the base case (q_f of the
    profile's base-case monotonic test), so every point loads the same stresses."""
    input:
        study=STUDY,
        source=lambda w: acc_specimen(w.n),
        qf=mhbs_monotonic(BASE),
    output:
        scene=f"{RES}/accuracy/run_n{{n}}_ts{{ts}}_sf{{sf}}_{{fluid}}_c{{c}}.yaml",
        h5=f"{RES}/accuracy/run_n{{n}}_ts{{ts}}_sf{{sf}}_{{fluid}}_c{{c}}.h5",
    log:
        f"{LOGS}/accuracy_n{{n}}_ts{{ts}}_sf{{sf}}_{{fluid}}_c{{c}}.log",
    params:
        py=PY,
        make_scene=MAKE_SCENE,
        mhdem=MHDEM,
        profile=PROFILE_FILE,
        settings=RUN_SETTINGS,
        cycles=ACC["cycles"],
        fraction=ACC["q_cyc_fraction"],
        T=BASE[0],
        S=float(BASE[1]) / 100.0,
        sig=BASE[2],
        wait=acc_wait_policy,
    threads: acc_run_threads
    resources:
        mem_mb=SET["resources"]["mem_mb"],
        runtime=SET["resources"]["runtime_min"],
    shell:
        "{params.py} {params.make_scene} mhbs_cyclic {output.scene} --study {input.study} "
        "--profile {params.profile} --source {input.source} --qf-from {input.qf} --T {params.T} "
        "--S {params.S} --sigma {params.sig} --time-scale {wildcards.ts} --safety {wildcards.sf} "
        "--fluid {wildcards.fluid} --coupling {wildcards.c} --cycles {params.cycles} "
        "--q-cyc-fraction {params.fraction} --record energy && "
        "OMP_NUM_THREADS={threads} {params.wait} {params.mhdem} run {output.scene} "
        "-o {output.h5} --threads {threads} --timings > {log} 2>&1"


rule accuracy_knobs_table:
    input:
        [f"{RES}/accuracy/run_{r}.h5" for r in ACC_KNOB_RUNS],
    output:
        csv=f"{FIG}/accuracy_knobs.csv",
        png=f"{FIG}/accuracy_knobs.png",
    log:
        f"{LOGS}/accuracy_knobs.log",
    params:
        libdir=SCRIPTS,
        table=ACC_KNOB_TABLE,
        cycles_used_from=SET["cycles_used_from"],
        profile=PROFILE,
        reference=False,
    script:
        "../scripts/accuracy_cost.py"


rule accuracy_table:
    input:
        [f"{RES}/accuracy/run_{r}.h5" for r in ACC_RUNS],
    output:
        csv=f"{FIG}/accuracy_cost.csv",
        png=f"{FIG}/accuracy_cost.png",
    log:
        f"{LOGS}/accuracy_cost.log",
    params:
        libdir=SCRIPTS,
        table=ACC_TABLE,
        cycles_used_from=SET["cycles_used_from"],
        profile=PROFILE,
        reference=True,
    script:
        "../scripts/accuracy_cost.py"
