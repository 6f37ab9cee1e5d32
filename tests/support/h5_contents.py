"""Bitwise comparison of two mhdem result files, shared by the determinism, resume and timings
tests. Compared: every dataset (dtype, shape, bytes) and every attribute of every object, except
/provenance (code version, host, start time, threads) and the run's own clock readings in
/summary (RUN_CLOCK_KEYS): those describe how the run went, not what it computed."""
import h5py
import numpy as np

# /summary keys that measure the machine, not the physics: wall and CPU time, --timings.
RUN_CLOCK_KEYS = {"wall_s", "cpu_s"}
RUN_CLOCK_PREFIX = "timing_"


def _is_clock(name, key):
    return name == "/summary" and (key in RUN_CLOCK_KEYS or key.startswith(RUN_CLOCK_PREFIX))


def contents(path):
    """{object path: bytes-comparable value} for every dataset and attribute."""
    items = {}
    with h5py.File(path, "r") as f:
        def attrs(name, obj):
            for k, v in obj.attrs.items():
                if _is_clock(name, k):
                    continue
                items[f"{name}@{k}"] = repr(v) if not isinstance(v, np.ndarray) else \
                    (v.dtype.str, v.shape, v.tobytes())

        def visit(name, obj):
            full = "/" + name
            if full == "/provenance" or full.startswith("/provenance/"):
                return
            if isinstance(obj, h5py.Dataset):
                v = obj[()]
                items[full] = (obj.dtype.str, obj.shape,
                               v.tobytes() if isinstance(v, np.ndarray) else repr(v))
            attrs(full, obj)
        attrs("/", f)
        f.visititems(visit)
    return items


def compare(a, b):
    """Asserts that results a and b hold the same objects with the same bytes; returns the count."""
    ca, cb = contents(a), contents(b)
    assert ca.keys() == cb.keys(), f"different objects: {sorted(ca.keys() ^ cb.keys())[:10]}"
    differ = [k for k in ca if ca[k] != cb[k]]
    assert not differ, f"{a} vs {b}: {len(differ)} objects differ, e.g. {differ[:8]}"
    return len(ca)
