# Fig. 5 (material functions of the engine via mhdem-material) and Fig. 7 (the verification runs
# of physics.md §6.8 via mhdem-validate).


rule material_scene:
    input:
        profile=PROFILE_FILE,
        study=STUDY,
    output:
        f"{RES}/material/material.yaml",
    log:
        f"{LOGS}/material_scene.log",
    params:
        py=PY,
        make_scene=MAKE_SCENE,
    shell:
        "{params.py} {params.make_scene} material {output} --study {input.study} "
        "--profile {input.profile} --T 283 --S 0.25 > {log} 2>&1"


rule material_curves:
    """q_max(strain rate) at the study's temperatures: the calibrated rate law and the published
    sign (mh.rate.sign_fix=false), both from material/mh_strength.hpp."""
    input:
        scene=f"{RES}/material/material.yaml",
    output:
        study=f"{RES}/material/rate_dependency.csv",
        published=f"{RES}/material/rate_dependency_published_sign.csv",
    params:
        tool=MATERIAL,
        temps=lambda w: ",".join(lab(t) for t in config["series_defs"].get("T02", {"T_K": [268, 274, 283]})["T_K"]),
    log:
        f"{LOGS}/material.log",
    shell:
        "{params.tool} {input.scene} --temperatures {params.temps} > {output.study} 2> {log} && "
        "{params.tool} {input.scene} --temperatures {params.temps} --set mh.rate.sign_fix=false "
        "> {output.published} 2>> {log}"


rule settling:
    output:
        f"{RES}/validation/settling.csv",
    params:
        tool=VALIDATE,
        re=",".join(str(r) for r in SET["validation"]["settling_reynolds"]),
    log:
        f"{LOGS}/settling.log",
    threads: 1
    shell:
        "OMP_NUM_THREADS=1 {params.tool} settling --reynolds {params.re} -o {output} > {log} 2>&1"


rule terzaghi:
    output:
        f"{RES}/validation/terzaghi.csv",
    params:
        tool=VALIDATE,
        seed=SET["validation"]["terzaghi_seed"],
    log:
        f"{LOGS}/terzaghi.log",
    threads: 1
    resources:
        runtime=10,
    shell:
        "OMP_NUM_THREADS=1 {params.tool} terzaghi --seed {params.seed} -o {output} > {log} 2>&1"


rule validation:
    input:
        f"{FIG}/fig07_validation.png",
        f"{RES}/validation/settling.csv",
        f"{RES}/validation/terzaghi.csv",
