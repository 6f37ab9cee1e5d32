# The shared UCM specimen at the activation stress (sigma' = 0.2 MPa, drained at p0) and the pure
# sand consolidated from it to each sigma'_c. Every other run starts from these snapshots.
# Every run rule: make_scene.py writes the scene next to the result, then mhdem runs it.


rule specimen:
    """UCM generation (physics.md §5.2) + isotropic sigma' = 0.2 MPa, drained."""
    input:
        study=STUDY,
    output:
        scene=f"{RES}/specimen.yaml",
        h5=f"{RES}/specimen.h5",
    log:
        f"{LOGS}/specimen.log",
    params:
        py=PY,
        make_scene=MAKE_SCENE,
        mhdem=MHDEM,
        profile=PROFILE_FILE,
        settings=RUN_SETTINGS,
    # Every other run waits for this one, so its threads would idle otherwise; and it runs alone,
    # so its threads spin at the barriers rather than sleep (passive waits cost more than the
    # work at these sizes, docs/performance.md).
    threads: SPECIMEN_THREADS
    # Before any other ready job (the accuracy sweep's specimens are ready at the start too): the
    # scheduler maximises the sum of the started jobs' priorities, and every run but those waits
    # for this one. 50 outweighs two of them (accuracy.smk).
    priority: 50
    resources:
        mem_mb=SET["resources"]["mem_mb"],
        runtime=SET["resources"]["runtime_min"],
    shell:
        "{params.py} {params.make_scene} specimen {output.scene} --study {input.study} "
        "--profile {params.profile} && "
        "OMP_NUM_THREADS={threads} {params.mhdem} run {output.scene} "
        "-o {output.h5} --threads {threads} > {log} 2>&1"


rule sand_consolidate:
    """Pure sand: drained isotropic consolidation of the specimen to sigma'_c."""
    input:
        study=STUDY,
        specimen=f"{RES}/specimen.h5",
    output:
        scene=f"{RES}/sand/consol_s{{sig}}.yaml",
        h5=f"{RES}/sand/consol_s{{sig}}.h5",
    log:
        f"{LOGS}/sand_consol_s{{sig}}.log",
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
        "{params.py} {params.make_scene} sand_consolidate {output.scene} --study {input.study} "
        "--profile {params.profile} --source {input.specimen} --sigma {wildcards.sig} && "
        "OMP_NUM_THREADS={threads} OMP_WAIT_POLICY=passive {params.mhdem} run {output.scene} "
        "-o {output.h5} --threads {threads} > {log} 2>&1"
