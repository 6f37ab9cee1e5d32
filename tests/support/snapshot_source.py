"""The scene lines that start a run from a snapshot of an earlier result (tests only)."""
import h5py


def snapshot_source(path, stage, hint=""):
    """particles/walls YAML for the end snapshot of `stage` in result `path`; exits with a
    one-line message (plus `hint`) if there is none."""
    with h5py.File(path, "r") as f:
        for key in sorted(f["snapshots"].keys(), key=int):
            s = f["snapshots"][key]
            if s.attrs["label"] == "end" and s.attrs["stage"] == stage:
                left, right, bottom, top = s["walls/position"][()]
                return (f"particles: {{source: snapshot, file: {path}, snapshot: {key}}}\n"
                        f"walls: {{x_min: {left!r}, x_max: {right!r}, y_min: {bottom!r}, "
                        f"y_max: {top!r}}}\n")
    raise SystemExit(f"{path}: no end snapshot of stage {stage}{hint}")
