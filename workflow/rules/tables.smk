# Tables (from the configs and the results) and the self-contained index page.
TABLES = [f"{FIG}/table1_parameters.md", f"{FIG}/table2_scheme.md", f"{FIG}/summary.csv",
          f"{FIG}/trends.md"]


rule tables:
    input:
        TABLES,


rule table1_parameters:
    input:
        study=STUDY,
        profile=PROFILE_FILE,
    output:
        f"{FIG}/table1_parameters.md",
    log:
        f"{LOGS}/table1.log",
    params:
        libdir=SCRIPTS,
    script:
        "../scripts/table1_parameters.py"


rule table2_scheme:
    input:
        series=[os.path.join(ROOT, "configs", "series", f"{s}.yaml") for s in config["series"]],
        profile=PROFILE_FILE,
    output:
        f"{FIG}/table2_scheme.md",
    log:
        f"{LOGS}/table2.log",
    params:
        libdir=SCRIPTS,
        conditions={s: series_conditions(s) for s in MHBS_SERIES},
        sand_sigmas=SAND_SIGMAS,
        sand_cyclic=SAND_CYCLIC,
    script:
        "../scripts/table2_scheme.py"


rule summary_csv:
    input:
        runs=ALL_RUNS,
    output:
        f"{FIG}/summary.csv",
    log:
        f"{LOGS}/summary.log",
    params:
        libdir=SCRIPTS,
        first=SET["cycles_used_from"],
        profile=PROFILE,
    script:
        "../scripts/summary_csv.py"


rule trends:
    input:
        summary=f"{FIG}/summary.csv",
        settling=f"{RES}/validation/settling.csv",
        terzaghi=f"{RES}/validation/terzaghi.csv",
        base=BASE_SAND,
        base_mhbs=mhbs_cyclic(BASE, "qmhbs"),
        sand=sand_cyclic(SAND_CYCLIC[0]) if SAND_CYCLIC else [],
        runs=ALL_RUNS,
    output:
        f"{FIG}/trends.md",
    log:
        f"{LOGS}/trends.log",
    params:
        libdir=SCRIPTS,
        conditions={s: series_conditions(s) for s in MHBS_SERIES},
        base=list(BASE),
        grid=config["study"]["grid"],
        first=SET["cycles_used_from"],
        profile=PROFILE,
    script:
        "../scripts/trends.py"


rule index_html:
    input:
        figures=FIGURES,
        tables=TABLES,
        profile=PROFILE_FILE,
    output:
        f"{FIG}/index.html",
    log:
        f"{LOGS}/index.log",
    params:
        libdir=SCRIPTS,
        profile=PROFILE,
    script:
        "../scripts/index_html.py"
