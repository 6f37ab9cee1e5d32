# One rule per figure; each asks only for the runs it shows.
BASE_SAND = mhbs_cyclic(BASE, "qsand")   # the base case (physics.md §7.4) at q_cyc,sand
# Moments for the renderer: the named snapshots (docs/output-schema.md).
AT_O = "O"
AT_OABC = "O,A,B,C"
AT_OABCD = "O,A,B,C,D"

FIGURES = [f"{FIG}/{n}.png" for n in (
    "fig05_rate_dependency", "fig07_validation", "fig08_sample_grid", "fig09_sand_liquefaction",
    "fig11_mhbs_loops", "fig12_excess_pore_pressure", "fig13_force_chains", "fig14_fabric",
    "fig15_apr", "fig16_temperature", "fig17_bond_rates_temperature", "fig18_saturation",
    "fig19_bond_rates_saturation", "fig20_confining", "fig21_bond_rates_confining")]


rule figures:
    input:
        FIGURES,


rule fig05_rate_dependency:
    input:
        study=f"{RES}/material/rate_dependency.csv",
        published=f"{RES}/material/rate_dependency_published_sign.csv",
    output:
        f"{FIG}/fig05_rate_dependency.png",
    log:
        f"{LOGS}/fig05_rate_dependency.log",
    params:
        libdir=SCRIPTS,
    script:
        "../scripts/fig05_rate_dependency.py"


rule fig07_validation:
    input:
        settling=f"{RES}/validation/settling.csv",
        terzaghi=f"{RES}/validation/terzaghi.csv",
    output:
        f"{FIG}/fig07_validation.png",
    log:
        f"{LOGS}/fig07_validation.log",
    params:
        libdir=SCRIPTS,
    script:
        "../scripts/fig07_validation.py"


rule fig09_sand_liquefaction:
    input:
        run=sand_cyclic(SAND_CYCLIC[0] if SAND_CYCLIC else "1"),
    output:
        f"{FIG}/fig09_sand_liquefaction.png",
    log:
        f"{LOGS}/fig09_sand_liquefaction.log",
    params:
        libdir=SCRIPTS,
        title="Pure sand, undrained cyclic at q_cyc,sand",
    script:
        "../scripts/fig_loops.py"


rule fig11_mhbs_loops:
    input:
        run=BASE_SAND,
        run2=mhbs_cyclic(BASE, "qmhbs"),
    output:
        f"{FIG}/fig11_mhbs_loops.png",
    log:
        f"{LOGS}/fig11_mhbs_loops.log",
    params:
        libdir=SCRIPTS,
        title=f"MHBS base case ({cid(BASE)}), undrained cyclic",
    script:
        "../scripts/fig_loops.py"


rule fig12_excess_pore_pressure:
    input:
        run=BASE_SAND,
    output:
        f"{FIG}/fig12_excess_pore_pressure.png",
    log:
        f"{LOGS}/fig12_excess_pore_pressure.log",
    params:
        libdir=SCRIPTS,
    script:
        "../scripts/fig12_excess_pore_pressure.py"


for _fig, _series, _what in (("fig16_temperature", "T02", "moduli"),
                             ("fig17_bond_rates_temperature", "T02", "bond_rates"),
                             ("fig18_saturation", "T03", "moduli"),
                             ("fig19_bond_rates_saturation", "T03", "bond_rates"),
                             ("fig20_confining", "T01", "moduli"),
                             ("fig21_bond_rates_confining", "T01", "bond_rates")):

    rule:
        name:
            _fig
        input:
            **series_inputs(_series),
        output:
            f"{FIG}/{_fig}.png",
        log:
            f"{LOGS}/{_fig}.log",
        params:
            libdir=SCRIPTS,
            series=_series,
            what=_what,
            vary=config["series_defs"].get(_series, {}).get("vary", ""),
            first=SET["cycles_used_from"],
        script:
            "../scripts/fig_series.py"


# --- renderer figures (mhdem-render, issue 7; named moments O-D and recorders of schema v2) -----
rule fig08_sample_grid:
    input:
        BASE_SAND,
    output:
        f"{FIG}/fig08_sample_grid.png",
    log:
        f"{LOGS}/fig08.log",
    params:
        render=RENDER,
        width=SET["render_width"],
        at=AT_O,
    shell:
        "{params.render} sample {input} --at {params.at} --width {params.width} -o {output} > {log} 2>&1"


rule fig13_force_chains:
    input:
        BASE_SAND,
    output:
        f"{FIG}/fig13_force_chains.png",
    log:
        f"{LOGS}/fig13.log",
    params:
        render=RENDER,
        width=SET["render_width"],
        at=AT_OABC,
    shell:
        "{params.render} panel {input} --view force-chains --at {params.at} --width {params.width} -o {output} > {log} 2>&1"


rule fig14_fabric:
    input:
        BASE_SAND,
    output:
        f"{FIG}/fig14_fabric.png",
    log:
        f"{LOGS}/fig14.log",
    params:
        render=RENDER,
        width=SET["render_width"],
        at=AT_OABCD,
    shell:
        "{params.render} panel {input} --view fabric-rose --set all --at {params.at} --width {params.width} -o {output} > {log} 2>&1"


rule fig15_apr:
    input:
        BASE_SAND,
    output:
        f"{FIG}/fig15_apr.png",
    log:
        f"{LOGS}/fig15.log",
    params:
        render=RENDER,
        width=SET["render_width"],
        at=AT_OABC,
    shell:
        "{params.render} panel {input} --view field --quantity apr --at {params.at} --width {params.width} -o {output} > {log} 2>&1"
