#!/usr/bin/python3
"""Interruptions lose nothing (issue 10, item 4): `mhdem run --checkpoint-every N` killed with
SIGKILL at a random moment (seeded) after its first checkpoint, then `mhdem run --resume`, gives
an OUT.h5 whose datasets and attributes are bitwise those of an uninterrupted run (except
/provenance and the clock readings wall_s, cpu_s, timing_* in /summary). Also: --resume without
a checkpoint starts over (one line), a checkpoint of another config or another build of mhdem
is refused (exit 2, one line), one taken at another checkpoint interval is resumed, and an
unwritable output folder is a one-line error that leaves no file.
usage: resume_after_kill.py MHDEM WORKDIR SCENE.yaml [--set ...]..."""
import os
import random
import shutil
import signal
import subprocess
import sys
import time

import h5py

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from h5_contents import contents as collect  # noqa: E402


def config_lines(path):
    with h5py.File(path, "r") as f:
        text = f["config"][()]
    return (text.decode() if isinstance(text, bytes) else text).splitlines()


def kill_after_first_checkpoint(p, ckpt):
    """SIGKILL the run p once its first checkpoint exists; the run must not end before that
    (it would delete the checkpoint, and the resume after it would start from the beginning)."""
    while not os.path.exists(ckpt):
        if p.poll() is not None:
            sys.exit("run ended before its first checkpoint: lower --checkpoint-every")
        time.sleep(0.01)
    p.send_signal(signal.SIGKILL)
    p.wait()
    assert os.path.exists(ckpt), "no checkpoint left by the killed run"


def main():
    mhdem, work, scene = sys.argv[1:4]
    extra = sys.argv[4:]
    every = "400"
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    ref = os.path.join(work, "ref.h5")
    base = [mhdem, "run", scene, "--quiet", "--checkpoint-every", every] + extra
    subprocess.run(base + ["-o", ref], check=True)
    out = os.path.join(work, "out.h5")
    ckpt = out + ".ckpt"
    rng = random.Random(20240610)
    p = subprocess.Popen(base + ["-o", out])
    while not os.path.exists(ckpt):
        if p.poll() is not None:
            sys.exit("run ended before its first checkpoint: lower --checkpoint-every")
        time.sleep(0.01)
    time.sleep(rng.uniform(0.0, 1.0))
    if p.poll() is None:
        p.send_signal(signal.SIGKILL)
        p.wait()
        assert not os.path.exists(out), "a killed run left OUT.h5"
        print("killed after the first checkpoint")
    r = subprocess.run(base + ["-o", out, "--resume"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    a, b = collect(ref), collect(out)
    assert a.keys() == b.keys(), sorted(set(a) ^ set(b))[:10]
    bad = [k for k in a if a[k] != b[k]]
    assert not bad, f"differ: {bad[:10]}"
    assert not os.path.exists(ckpt), "checkpoint not removed after the run completed"
    print(f"resumed run bitwise identical ({len(a)} datasets and attributes)")
    # --resume without a checkpoint: starts from the beginning.
    r = subprocess.run(base + ["-o", os.path.join(work, "fresh.h5"), "--resume"],
                       capture_output=True, text=True)
    assert r.returncode == 0 and collect(os.path.join(work, "fresh.h5")) == a, r.stderr
    # A checkpoint of another config: exit 2, one line.
    kill_after_first_checkpoint(subprocess.Popen(base + ["-o", out]), ckpt)
    r = subprocess.run(base + ["-o", out, "--resume", "--set", "seed=99"],
                       capture_output=True, text=True)
    assert r.returncode == 2 and r.stderr.count("\n") == 1 and "different config" in r.stderr, \
        (r.returncode, r.stderr)
    # Another build of the engine (here the same executable with one byte appended, which still
    # runs; in practice another compiler, -march=native, or a dirty tree under the same `git
    # describe`): refused, exit 2, one line, the checkpoint kept; this build then resumes it.
    other_build = os.path.join(work, "mhdem_other_build")
    shutil.copyfile(mhdem, other_build)
    with open(other_build, "ab") as f:
        f.write(b"\0")
    os.chmod(other_build, 0o755)
    r = subprocess.run([other_build] + base[1:] + ["-o", out, "--resume"], capture_output=True,
                       text=True)
    assert r.returncode == 2 and r.stderr.count("\n") == 1 and \
        "expected a checkpoint of mhdem" in r.stderr, (r.returncode, r.stderr)
    assert os.path.exists(ckpt), "a refused checkpoint was removed"
    r = subprocess.run(base + ["-o", out, "--resume"], capture_output=True, text=True)
    assert r.returncode == 0 and collect(out) == a, r.stderr
    print("a checkpoint of another build refused, then resumed by its own")
    # Another checkpoint interval (results do not depend on it): resumed all the same, and only
    # /config's checkpoint_every line tells the two results apart.
    kill_after_first_checkpoint(subprocess.Popen(base + ["-o", out]), ckpt)
    # Not quiet: the stage it resumes in says that its time is since the resume (its rate and
    # ETA leave out the steps done before, which took no time in this process), no other does.
    other = [mhdem, "run", scene, "--checkpoint-every", "250"] + extra
    r = subprocess.run(other + ["-o", out, "--resume"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    done = [line for line in r.stderr.splitlines() if ": done (" in line]
    assert "mhdem: resuming from" in r.stderr, r.stderr
    assert done and sum("since the resume" in line for line in done) == 1, r.stderr
    c = collect(out)
    assert c.keys() == a.keys()
    assert [k for k in a if a[k] != c[k]] == ["/config"], [k for k in a if a[k] != c[k]][:10]
    changed = set(config_lines(ref)) ^ set(config_lines(out))
    assert all("checkpoint_every" in line for line in changed), changed
    print("resumed with another checkpoint interval: identical but for /config's interval")
    # Unwritable output folder: one line, no file.
    r = subprocess.run(base + ["-o", os.path.join(work, "missing", "x.h5")],
                       capture_output=True, text=True)
    assert r.returncode != 0 and r.stderr.strip().count("\n") == 0, r.stderr
    assert not os.path.exists(os.path.join(work, "missing"))
    print("ok")


if __name__ == "__main__":
    main()
