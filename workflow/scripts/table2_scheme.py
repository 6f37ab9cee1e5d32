"""Table 2: the test scheme (series, conditions, runs) from the series configs."""

conds = snakemake.params.conditions
with open(snakemake.output[0], "w") as f:
    f.write("# Table 2: test scheme\n\nGenerated from `configs/series/*.yaml`. Every MHBS "
            "condition is sheared drained (q_f,MHBS) and cycled undrained at q_cyc,sand and at "
            "q_cyc,MHBS (5/6 of q_f).\n\n")
    f.write("| series | T (K) | S_MH (%) | sigma'_c (MPa) | runs |\n|---|---|---|---|---|\n")
    for s, cs in conds.items():
        for t, sm, g in cs:
            f.write(f"| {s} | {t} | {sm} | {g} | monotonic, cyclic q_cyc,sand, cyclic q_cyc,MHBS |\n")
    for g in snakemake.params.sand_sigmas:
        runs = "consolidation, monotonic" + (", cyclic q_cyc,sand" if g in snakemake.params.sand_cyclic else "")
        f.write(f"| sand | - | 0 | {g} | {runs} |\n")
