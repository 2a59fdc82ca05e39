#!/usr/bin/env bash
# Issue #19: the camera-IMU time offset as an EKF state (omnivo_run --imu --online-time-offset) on the office
# figure-of-eight rendered with known offsets, over seeds that no setting was tuned on (the tuning seed is 0).
# Each seed's images are rendered once by omni_sim (offset 0); the offset sequences share those images and take
# the IMU of `omni_sim --trajectory-only --time-offset X` for the same seed (the same samples, stamps + X: what
# omni_sim --time-offset X writes). Prints the table (estimate per seed and offset, |estimate - truth|, the
# final displacement and scale error of the run) and the same runs without the state (the clean figures).
#   usage: omnivo_time_offset_bench.sh BUILD_DIR [--work DIR] [--seeds "1 2 3"] [--offsets "-0.03 0 0.03"]
#   --work     sequences and results (default /tmp/omnivo_time_offset_bench); renders and runs are reused
# Exit codes: 0 table printed, 2 bad arguments or a tool missing.
set -euo pipefail

BENCH_NAME=omnivo_time_offset_bench
# shellcheck source=modules/omnivio/bench/bench_args.sh
source "$(dirname "${BASH_SOURCE[0]}")/bench_args.sh"
[[ $# -ge 1 ]] || die "usage: omnivo_time_offset_bench.sh BUILD_DIR [--work DIR] [--seeds LIST] [--offsets LIST]"
build=$1; shift
work=/tmp/omnivo_time_offset_bench
seeds="1 2 3"
offsets="-0.03 0 0.03"
while [[ $# -gt 0 ]]; do
  case $1 in
    --work) work=${2:?--work needs a folder}; shift 2 ;;
    --seeds) seeds=${2:?--seeds needs a list}; shift 2 ;;
    --offsets) offsets=${2:?--offsets needs a list}; shift 2 ;;
    *) die "unknown argument '$1'" ;;
  esac
done
# shellcheck disable=SC2086  # a list of seeds
check_seeds $seeds
for x in $offsets; do [[ $x =~ ^-?[0-9]*\.?[0-9]+$ ]] || die "--offsets must hold seconds, got '$x'"; done
sim=$(tool "$build" omni_sim); run=$(tool "$build" omnivo_run)
mkdir -p "$work"

json() { grep -o "\"$2\": [-0-9.e+]*" "$1" | head -1 | awk '{print $2}'; }

sequence() {  # sequence SEED OFFSET -> folder (rendered or assembled once)
  local base=$work/office_eight_s$1
  if [[ ! -f $base/summary.json ]]; then
    echo "rendering $base ..." >&2
    "$sim" --scene office_eight --seed "$1" --out "$base" --force >/dev/null 2>"$base.render.log"
  fi
  if awk -v x="$2" 'BEGIN { exit !(x == 0) }'; then echo "$base"; return; fi
  local dir=$work/office_eight_s$1_dt$2
  if [[ ! -f $dir/imu0/data.csv ]]; then
    "$sim" --scene office_eight --seed "$1" --trajectory-only --time-offset "$2" --out "$dir.imu" --force >/dev/null 2>&1
    mkdir -p "$dir"
    for f in "$base"/*; do [[ $(basename "$f") == imu0 ]] || ln -sfn "$f" "$dir/$(basename "$f")"; done
    rm -rf "$dir/imu0"
    cp -r "$dir.imu/imu0" "$dir/imu0"
  fi
  echo "$dir"
}

rows=()
runone() {  # runone SEED OFFSET MODE ARGS...
  local seed=$1 dt=$2 mode=$3; shift 3
  local seq out
  seq=$(sequence "$seed" "$dt")
  out=$work/out_s${seed}_dt${dt}_$mode
  [[ -f $out/fusion.json && -f $out/eval.json ]] ||
    "$run" --sequence "$seq" --out "$out" --imu --eval --quiet --force "$@" >"$out.log" 2>&1 || true
  if [[ ! -f $out/eval.json ]]; then rows+=("$seed $dt $mode fail fail fail fail fail"); return; fi
  local est sig fd sc
  est=$(json "$out/fusion.json" time_offset_s); sig=$(json "$out/fusion.json" time_offset_sigma_s)
  fd=$(json "$out/eval.json" final_displacement_m); sc=$(json "$out/eval.json" scale_error)
  rows+=("$seed $dt $mode $(awk -v e="$est" -v t="$dt" -v s="$sig" -v f="$fd" -v c="$sc" 'BEGIN {
    d = e - t; if (d < 0) d = -d; printf "%.3f %.3f %.3f %.4f %+.3f", 1e3 * e, 1e3 * d, 1e3 * s, f, 100 * c }')")
}

for s in $seeds; do
  for x in $offsets; do
    runone "$s" "$x" online --online-time-offset
    runone "$s" "$x" fixed0
  done
done

echo "### Camera-IMU time offset as an EKF state (office_eight, 480 x 480, seeds: $seeds; tuning seed 0 not among them)"
echo
echo "Machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), $(uname -sr);" \
     "shared with other jobs (load $(cut -d' ' -f1-3 /proc/loadavg))."
echo "Command: $0 $build --work $work --seeds \"$seeds\" --offsets \"$offsets\""
echo "online: omnivo_run --imu --online-time-offset (the state); fixed0: omnivo_run --imu (no state, offset taken as 0)."
echo
echo "| seed | true offset ms | mode | EKF offset ms | abs(error) ms | sigma ms | final displ. m | scale error % |"
echo "|---|---|---|---|---|---|---|---|"
printf '%s\n' "${rows[@]}" | awk '{ printf "| %s | %g | %s | %s | %s | %s | %s | %s |\n", $1, 1e3 * $2, $3, $4, $5, $6, $7, $8 }'
echo
printf '%s\n' "${rows[@]}" | awk '$3 == "online" && $4 != "fail" { n++; if ($5 > w) w = $5; if ($5 <= 1) ok++ }
  END { printf "online runs: %d, within 1 ms of the truth: %d, worst abs(error) %.3f ms\n", n, ok, w }'
