# snakemake --profile workflow/profiles/slurm [TARGET ...]   (Snakemake 7 --cluster syntax; one
# sbatch job per rule, threads/memory/time from each rule's threads and resources)
cluster: >-
  mkdir -p results/slurm-logs &&
  sbatch --parsable -c {threads} --mem={resources.mem_mb} --time={resources.runtime}
  -J mhdem-{rule} -o results/slurm-logs/{rule}-%j.out
cluster-cancel: scancel
jobs: 2
default-resources:
  - mem_mb=1000
  - runtime=30
latency-wait: 30
keep-going: true
rerun-incomplete: true
printshellcmds: false
local-cores: 1
