#!/usr/bin/python3
"""The pair pass's loop (pair_forces_vector_pass) is vectorised in every instantiation of
pair_kernels.cpp, read from GCC's -fopt-info-vec-optimized-missed report of that file
(engine/CMakeLists.txt). GCC appends to the report at each compile, so the last entries for the
loop's line are the current build's: one per instantiation, each "loop vectorized" (were GCC
ever to name the loop by a line outside the window below, the current compile would add none
and the count would come from earlier ones: keep the window in step with the pass).
Why a test: a rewrite of two lines in the loop once left the 8 energy instantiations scalar,
bitwise the same results and cyclic runs 1.3-1.6x slower, seen only in a profile
(docs/performance.md, round 9).
usage: check_pair_pass_vectorised.py REPORT OBJECT pair_forces.hpp pair_kernels.cpp"""
import os
import re
import sys

# GCC writes the report while it optimises, the object file at the end of the same compile.
SAME_COMPILE_S = 600


def loop_line(header):
    """The line of the loop under the vector pass's `omp simd` pragma (the only one with it)."""
    with open(header) as f:
        lines = f.read().splitlines()
    marks = [k for k, l in enumerate(lines) if "#pragma omp simd safelen(8) reduction(| : any_scalar)" in l]
    assert len(marks) == 1, f"{header}: expected one vector-pass pragma, found {len(marks)}"
    return marks[0] + 2  # 1-based line of the `for` below it


def check_fresh(report, obj):
    """The report must come from the compile that wrote the object (not so after a ccache hit)."""
    if not os.path.exists(report):
        sys.exit(f"{report}: no vectorisation report: expected GCC to write it when compiling "
                 f"pair_kernels.cpp (rebuild: touch engine/src/contact/pair_kernels.cpp)")
    lag = os.path.getmtime(obj) - os.path.getmtime(report)
    if lag > SAME_COMPILE_S:
        sys.exit(f"{report}: expected the report of the compile that wrote {obj}, but it is "
                 f"{lag:.0f} s older (a compiler cache?); touch engine/src/contact/pair_kernels.cpp "
                 f"and rebuild")


def main(report, obj, header, kernels):
    check_fresh(report, obj)
    line = loop_line(header)
    with open(kernels) as f:
        expected = sum(1 for l in f if l.startswith("template void pair_forces<"))
    assert expected == 16, f"{kernels}: expected 16 pair_forces instantiations, found {expected}"
    # GCC names the loop by a statement of its body (the first loads, 2 lines below the `for`);
    # the `for` line's own report is the reduction's lane loop, vectorised whatever the body.
    pattern = re.compile(r"pair_forces\.hpp:(\d+):\d+: (optimized: loop vectorized|missed: couldn't vectorize loop)")
    with open(report) as f:
        entries = [m.group(2) for m in map(pattern.search, f)
                   if m and line < int(m.group(1)) <= line + 4]
    assert len(entries) >= expected, (f"{report}: expected >= {expected} reports for the loop at "
                                      f"pair_forces.hpp:{line}, found {len(entries)}")
    latest = entries[-expected:]
    scalar = sum(1 for e in latest if not e.startswith("optimized"))
    assert scalar == 0, (f"pair_forces.hpp:{line}: expected the loop vectorised in all {expected} "
                         f"instantiations, {scalar} are not (see {report})")
    print(f"pair_forces.hpp:{line}: vectorised in all {expected} instantiations")


if __name__ == "__main__":
    if len(sys.argv) != 5:
        sys.exit(__doc__)
    main(*sys.argv[1:])
