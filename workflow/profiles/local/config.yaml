# snakemake --profile workflow/profiles/local [TARGET ...]   (run from the repository root)
cores: 2
keep-going: true
printshellcmds: false
rerun-incomplete: true
latency-wait: 5
