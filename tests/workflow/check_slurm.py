#!/usr/bin/python3
"""The workflow's SLURM profile on a one-node cluster (issue 8): `validation` (the Fig. 7 runs of
mhdem-validate and the figure) is built again through workflow/profiles/slurm, each job by sbatch.

    check_slurm.py ROOT BUILD SLURM_DIR

SLURM_DIR holds a cluster started by scripts/slurm-local (the CTest fixture starts and stops it).
The outputs already exist after the smoke profile, so the three rules are forced to run again.
That SLURM ran them is shown by Snakemake's sbatch job ids and a SLURM log per job written during
this run; the rewritten results must equal the local run's byte for byte (mhdem-validate is
deterministic), so the cluster jobs ran the same tools on the same inputs.
"""
import os
import re
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from check_workflow import not_blank, png_info  # noqa: E402

FORCED = ["settling", "terzaghi", "fig07_validation"]


def main(root, build, slurm_dir):
    env = dict(os.environ, SLURM_CONF=os.path.join(slurm_dir, "slurm.conf"))
    res = os.path.join(root, "results", "smoke")
    csvs = [os.path.join(res, "validation", f"{name}.csv") for name in ("settling", "terzaghi")]
    png = os.path.join(root, "figures", "smoke", "fig07_validation.png")
    for path in csvs + [png]:
        assert os.path.exists(path), f"{path}: missing (the smoke profile runs before this test)"
    local = [open(path, "rb").read() for path in csvs]
    start = time.time()
    cmd = ["/usr/bin/snakemake", "validation", "--profile", "workflow/profiles/slurm",
           "--forcerun", *FORCED, "--config", "profile=smoke", f"build_dir={build}"]
    run = subprocess.Popen(cmd, cwd=root, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                           text=True)
    try:
        log, _ = run.communicate(timeout=900)  # about 50 s here; far more means a stuck job
    except subprocess.TimeoutExpired:
        run.terminate()  # SIGTERM: Snakemake cancels its cluster jobs (cluster-cancel) and unlocks
        log, _ = run.communicate(timeout=120)
        raise AssertionError(f"snakemake through SLURM did not finish in 900 s:\n{log[-4000:]}")
    assert run.returncode == 0, f"snakemake through SLURM failed ({run.returncode}):\n{log[-4000:]}"

    # Snakemake prints, per job, "Submitted job J with external jobid 'ID'." (sbatch --parsable).
    external = re.findall(r"Submitted job \d+ with external jobid '(\d+)'", log)
    assert len(external) == len(FORCED), f"expected {len(FORCED)} sbatch submissions, got {external}:\n{log[-4000:]}"
    logs = os.path.join(root, "results", "slurm-logs")
    for rule in FORCED:
        found = [f for f in os.listdir(logs) if re.fullmatch(rf"{rule}-(\d+)\.out", f)
                 and f.split("-")[-1][:-4] in external
                 and os.path.getmtime(os.path.join(logs, f)) >= start]
        assert len(found) == 1, f"{rule}: no SLURM log of this run in {logs} (jobs {external})"
        print(f"{rule}: SLURM job {found[0][len(rule) + 1:-4]}")

    for path, before in zip(csvs, local):
        assert os.path.getmtime(path) >= start, f"{path}: not rewritten by the SLURM run"
        assert open(path, "rb").read() == before, f"{path}: differs from the local run's"
    assert os.path.getmtime(png) >= start, f"{png}: not rewritten by the SLURM run"
    width, height = png_info(png)
    assert width >= 600 and height >= 300, f"{png}: {width} x {height} px"
    # Same threshold as the smoke outputs check: a plot has well over 1 % non-background pixels.
    assert not_blank(png) > 0.01, f"{png}: blank"
    print(f"{len(FORCED)} jobs through sbatch in {time.time() - start:.0f} s; results equal the local run's")


if __name__ == "__main__":
    main(*sys.argv[1:4])
