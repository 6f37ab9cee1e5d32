#!/usr/bin/python3
"""The vectorised pair law's loops are vectorised in every instantiation: the unbonded pass
(pair_forces_vector_pass, pair_kernels.cpp) and the bonded pass (bonded_pair_vector_pass,
bonded_pair_kernels.cpp), both of which inline pair_lane. Read from GCC's
-fopt-info-vec-optimized-missed report of each file (engine/CMakeLists.txt). GCC names such a
loop by the first statement of the inlined lane (pair_lane's first line of code), and appends to
the report at each compile, so the last entries for that line are the current build's: one per
vector pass instantiated in the file, each "loop vectorized".
Why a test: a rewrite of two lines in the loop once left the 8 energy instantiations scalar,
bitwise the same results and cyclic runs 1.3-1.6x slower, seen only in a profile
(docs/performance.md, round 9); the bonded pass's loop stayed scalar until the lane returned no
record (round 12).
usage: check_pair_pass_vectorised.py pair_forces.hpp (REPORT OBJECT KERNELS.cpp PREFIX COUNT)...
  PREFIX: the instantiation lines' start in KERNELS.cpp; COUNT: how many there are, one vector
  pass each (the bonded pass's two strength-floor variants share theirs)."""
import os
import re
import sys

# GCC writes the report while it optimises, the object file at the end of the same compile.
SAME_COMPILE_S = 600
LANE_START = "const std::int32_t i = ci[q], j = cj[q];"


def lane_line(header):
    """The 1-based line of pair_lane's first statement (the name GCC gives the loops)."""
    with open(header) as f:
        lines = f.read().splitlines()
    starts = [k for k, l in enumerate(lines) if "inline std::int32_t pair_lane(" in l]
    assert len(starts) == 1, f"{header}: expected one pair_lane, found {len(starts)}"
    for k in range(starts[0], len(lines)):
        if lines[k].strip() == LANE_START:
            return k + 1
    sys.exit(f"{header}: expected '{LANE_START}' in pair_lane")


def check_fresh(report, obj):
    """The report must come from the compile that wrote the object (not so after a ccache hit)."""
    if not os.path.exists(report):
        sys.exit(f"{report}: no vectorisation report: expected GCC to write it when compiling "
                 f"{os.path.basename(obj)} (rebuild: touch its source)")
    lag = os.path.getmtime(obj) - os.path.getmtime(report)
    if lag > SAME_COMPILE_S:
        sys.exit(f"{report}: expected the report of the compile that wrote {obj}, but it is "
                 f"{lag:.0f} s older (a compiler cache?); touch its source and rebuild")


def check(line, report, obj, kernels, prefix, count):
    check_fresh(report, obj)
    with open(kernels) as f:
        instantiations = sum(1 for l in f if l.startswith(prefix))
    assert instantiations == count, (
        f"{kernels}: expected {count} '{prefix}' instantiations, found {instantiations}")
    pattern = re.compile(r"pair_forces\.hpp:(\d+):\d+: (optimized: loop vectorized|missed: couldn't vectorize loop)")
    with open(report) as f:
        entries = [m.group(2) for m in map(pattern.search, f) if m and int(m.group(1)) == line]
    assert len(entries) >= count, (f"{report}: expected >= {count} reports for the loop named "
                                   f"pair_forces.hpp:{line}, found {len(entries)}")
    latest = entries[-count:]
    scalar = sum(1 for e in latest if not e.startswith("optimized"))
    assert scalar == 0, (f"{kernels}: expected the loop vectorised in all {count} vector passes, "
                         f"{scalar} are not (see {report})")
    print(f"{os.path.basename(kernels)}: pair_forces.hpp:{line}: vectorised in all {count}")


def main(argv):
    if len(argv) < 6 or (len(argv) - 1) % 5 != 0:
        sys.exit(__doc__)
    line = lane_line(argv[0])
    for k in range(1, len(argv), 5):
        report, obj, kernels, prefix, count = argv[k:k + 5]
        check(line, report, obj, kernels, prefix, int(count))


if __name__ == "__main__":
    main(sys.argv[1:])
