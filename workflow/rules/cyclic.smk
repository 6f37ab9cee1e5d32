# Undrained cyclic biaxial tests (physics.md §7.3): pure sand at q_cyc,sand (liquefaction,
# Fig. 9) and every MHBS condition at q_cyc,sand and at q_cyc,MHBS (5/6 of the matching q_f,
# read by the engine from the monotonic result named in q_f_from).


rule sand_cyclic:
    input:
        study=STUDY,
        source=f"{RES}/sand/consol_s{{sig}}.h5",
        qf=f"{RES}/sand/mono_s{{sig}}.h5",
    output:
        scene=f"{RES}/sand/cyc_s{{sig}}.yaml",
        h5=f"{RES}/sand/cyc_s{{sig}}.h5",
    log:
        f"{LOGS}/sand_cyc_s{{sig}}.log",
    params:
        py=PY,
        make_scene=MAKE_SCENE,
        mhdem=MHDEM,
        profile=PROFILE_FILE,
        settings=RUN_SETTINGS,
        record=REC_SAND,
    threads: THREADS
    resources:
        mem_mb=SET["resources"]["mem_mb"],
        runtime=SET["resources"]["runtime_min"],
    shell:
        "{params.py} {params.make_scene} sand_cyclic {output.scene} --study {input.study} "
        "--profile {params.profile} --source {input.source} --qf-from {input.qf} "
        "--sigma {wildcards.sig} {params.record} && "
        "OMP_NUM_THREADS={threads} OMP_WAIT_POLICY=passive {params.mhdem} run {output.scene} "
        "-o {output.h5} --threads {threads} > {log} 2>&1"


rule mhbs_cyclic:
    input:
        study=STUDY,
        source=f"{RES}/specimen.h5",
        qf=qf_source,
    output:
        scene=f"{RES}/mhbs/cyc_T{{T}}_S{{S}}_s{{sig}}_{{amp}}.yaml",
        h5=f"{RES}/mhbs/cyc_T{{T}}_S{{S}}_s{{sig}}_{{amp}}.h5",
    log:
        f"{LOGS}/mhbs_cyc_T{{T}}_S{{S}}_s{{sig}}_{{amp}}.log",
    params:
        py=PY,
        make_scene=MAKE_SCENE,
        mhdem=MHDEM,
        profile=PROFILE_FILE,
        settings=RUN_SETTINGS,
        S=lambda w: float(w.S) / 100.0,
        record=REC_MHBS,
    threads: THREADS
    resources:
        mem_mb=SET["resources"]["mem_mb"],
        runtime=SET["resources"]["runtime_min"],
    shell:
        "{params.py} {params.make_scene} mhbs_cyclic {output.scene} --study {input.study} "
        "--profile {params.profile} --source {input.source} --qf-from {input.qf} --T {wildcards.T} "
        "--S {params.S} --sigma {wildcards.sig} {params.record} && "
        "OMP_NUM_THREADS={threads} OMP_WAIT_POLICY=passive {params.mhdem} run {output.scene} "
        "-o {output.h5} --threads {threads} > {log} 2>&1"
