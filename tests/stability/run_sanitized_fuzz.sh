#!/bin/sh
# The input fuzz test (fuzz_inputs.py) against an AddressSanitizer + UBSan build of mhdem.
# Configures build-asan/ (MHDEM_SANITIZE=ON, no tests, no benchmarks), builds only the mhdem
# target and runs the fuzz driver with a pool of at most 2 processes. Any ASan/UBSan report aborts
# the case (-fno-sanitize-recover), which the driver reports as a signal or a wrong exit code.
#
# usage: tests/stability/run_sanitized_fuzz.sh [extra fuzz_inputs.py options, e.g. --cases 1000]
# env:   BUILD_DIR (default <repo>/build-asan), JOBS (build jobs, default 2), SEED, CASES
set -eu
repo=$(cd "$(dirname "$0")/../.." && pwd)
build=${BUILD_DIR:-$repo/build-asan}
jobs=${JOBS:-2}
start=$(date +%s)
cmake -S "$repo" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DMHDEM_SANITIZE=ON \
  -DMHDEM_BUILD_TESTS=OFF -DMHDEM_BUILD_BENCH=OFF >/dev/null
cmake --build "$build" -j"$jobs" --target mhdem
built=$(date +%s)
# detect_leaks: the CLI exits through std::exit on usage errors; leaks there are not bugs.
# halt_on_error: the first report ends the process with a non-zero code the driver flags.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=0:halt_on_error=1:abort_on_error=0:exitcode=86}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1:exitcode=87}
status=0
/usr/bin/python3 "$repo/tests/stability/fuzz_inputs.py" "$build/bin/mhdem" "$repo/configs/scenes" \
  "$build/fuzz" --seed "${SEED:-20240610}" --cases "${CASES:-1500}" --jobs 2 --timeout 60 "$@" || status=$?
end=$(date +%s)
echo "run_sanitized_fuzz: build $((built - start)) s, fuzz $((end - built)) s, total $((end - start)) s"
exit $status
