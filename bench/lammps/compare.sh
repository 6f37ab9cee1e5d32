#!/usr/bin/env bash
# mhdem against LAMMPS on the same dense packing, one thread each, in one run (the machine is
# noisy: only the ratio is meaningful). Prints one line per code and their ratio.
# usage: bench/lammps/compare.sh [--case dense6000|dense60000] [--steps N]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
case_name=dense6000
steps=2000
while (($#)); do
  case "$1" in
    --case) case_name="$2"; shift 2 ;;
    --steps) steps="$2"; shift 2 ;;
    *) echo "bench/lammps/compare.sh: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
command -v lmp >/dev/null || { echo "bench/lammps/compare.sh: lmp not found (install the Debian package lammps)" >&2; exit 2; }
py=/usr/bin/python3
bin="${MHDEM_BIN:-${MHDEM_BUILD_DIR:-$root/build}/bin/mhdem}"
# Absolute, as in scripts/bench: the scenes resolve particles.file relative to their own folder.
work="$(realpath -m "${MHDEM_BUILD_DIR:-$root/build}")/bench"
mkdir -p "$work/lammps"
[ -f "$work/pack6000.h5" ] || "$root/scripts/bench" --case dense6000 --threads 1 --steps 10 >/dev/null
case "$case_name" in
  dense6000) tiles=1x1 ;;
  dense60000) tiles=5x2 ;;
  *) echo "bench/lammps/compare.sh: unknown case '$case_name'" >&2; exit 2 ;;
esac
csv="$work/$case_name.csv"
walls=$("$py" "$root/bench/make_packing.py" "$work/pack6000.h5" --tiles "$tiles" -o "$csv")
read -r xlo xhi ylo yhi < <(echo "$walls" | sed 's/--set walls\.[a-z_]*=//g')

# mhdem's automatic step and skin for this packing, from a 1-step run of the same scene.
probe="$work/lammps/$case_name.probe.h5"
# shellcheck disable=SC2086
"$bin" run "$root/bench/scenes/dense.yaml" -o "$probe" --quiet --set "particles.file=$csv" $walls \
  --set stages.shear.end.duration=1e-9 --set outputs.series_every=1 >/dev/null
read -r dt skin < <("$py" - "$probe" <<'PY'
import sys, h5py, yaml
with h5py.File(sys.argv[1], "r") as f:
    dt = f["series/time_step"][0]
    scene = yaml.safe_load(f["config"].asstr()[()])
print(repr(float(dt)), repr(float(scene["neighbour"]["skin"])))
PY
)
data="$work/lammps/$case_name.data"
"$py" "$root/bench/lammps/export_data.py" "$csv" --box "$xlo" "$xhi" "$ylo" "$yhi" -o "$data"
# gamma_n for restitution e = 0.5 at the mean pair mass (d = 7.5 mm): 2 zeta sqrt(k/m_eff).
gamman=$("$py" -c "import math; e=0.5; z=-math.log(e)/math.hypot(math.pi, math.log(e)); m=2650*math.pi*0.00375**2/2; print(2*z*math.sqrt(6e8/m))")

# shellcheck disable=SC2086
mh=$(OMP_WAIT_POLICY=passive "$bin" bench "$root/bench/scenes/dense.yaml" --name "$case_name" --threads 1 \
  --steps "$steps" --set "particles.file=$csv" $walls)
echo "$mh"
log="$work/lammps/$case_name.log"
OMP_NUM_THREADS=1 lmp -in "$root/bench/lammps/in.dense.lmp" -log "$log" -screen none \
  -var data "$data" -var dt "$dt" -var steps "$steps" -var skin "$skin" \
  -var kn 6.0e8 -var kt 4.0e8 -var gamman "$gamman" -var mu 0.5 \
  -var xlo "$xlo" -var xhi "$xhi" -var ylo "$ylo" -var yhi "$yhi"
loop=$(grep "^Loop time" "$log" | tail -1) # "Loop time of T on P procs for N steps with A atoms"
lt=$(echo "$loop" | awk '{print $4}')
atoms=$(echo "$loop" | awk '{print $12}')
lrate=$("$py" -c "print(f'{$atoms*$steps/$lt:.4g}')")
echo "name=${case_name}_lammps threads=1 particles=$atoms particle_steps_per_s=$lrate wall_s=$lt"
mrate=$(echo "$mh" | sed 's/.*particle_steps_per_s=\([^ ]*\).*/\1/')
echo "name=${case_name}_ratio mhdem_over_lammps=$("$py" -c "print(f'{$mrate/$lrate:.3g}')")"
