# Drained monotonic biaxial tests (physics.md §7.1 item 5): q_f,sand per sigma'_c and q_f,MHBS per
# condition; the cyclic amplitudes are 5/6 of these (read by the engine through q_f_from).


rule sand_monotonic:
    input:
        study=STUDY,
        source=f"{RES}/sand/consol_s{{sig}}.h5",
    output:
        scene=f"{RES}/sand/mono_s{{sig}}.yaml",
        h5=f"{RES}/sand/mono_s{{sig}}.h5",
    log:
        f"{LOGS}/sand_mono_s{{sig}}.log",
    params:
        py=PY,
        make_scene=MAKE_SCENE,
        mhdem=MHDEM,
        profile=PROFILE_FILE,
        settings=RUN_SETTINGS,
    threads: THREADS
    resources:
        mem_mb=SET["resources"]["mem_mb"],
        runtime=SET["resources"]["runtime_min"],
    shell:
        "{params.py} {params.make_scene} sand_monotonic {output.scene} --study {input.study} "
        "--profile {params.profile} --source {input.source} --sigma {wildcards.sig} && "
        "OMP_NUM_THREADS={threads} OMP_WAIT_POLICY=passive {params.mhdem} run {output.scene} "
        "-o {output.h5} --threads {threads} > {log} 2>&1"


rule mhbs_monotonic:
    """Bonds activated on the 0.2 MPa specimen at S_MH and T, consolidated, sheared drained."""
    input:
        study=STUDY,
        source=f"{RES}/specimen.h5",
    output:
        scene=f"{RES}/mhbs/mono_T{{T}}_S{{S}}_s{{sig}}.yaml",
        h5=f"{RES}/mhbs/mono_T{{T}}_S{{S}}_s{{sig}}.h5",
    log:
        f"{LOGS}/mhbs_mono_T{{T}}_S{{S}}_s{{sig}}.log",
    params:
        py=PY,
        make_scene=MAKE_SCENE,
        mhdem=MHDEM,
        profile=PROFILE_FILE,
        settings=RUN_SETTINGS,
        S=lambda w: float(w.S) / 100.0,
    threads: THREADS
    resources:
        mem_mb=SET["resources"]["mem_mb"],
        runtime=SET["resources"]["runtime_min"],
    shell:
        "{params.py} {params.make_scene} mhbs_monotonic {output.scene} --study {input.study} "
        "--profile {params.profile} --source {input.source} --T {wildcards.T} --S {params.S} "
        "--sigma {wildcards.sig} && "
        "OMP_NUM_THREADS={threads} OMP_WAIT_POLICY=passive {params.mhdem} run {output.scene} "
        "-o {output.h5} --threads {threads} > {log} 2>&1"
