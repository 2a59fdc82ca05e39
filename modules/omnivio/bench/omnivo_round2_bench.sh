#!/usr/bin/env bash
# Issue #19 baseline: the default VO (vision only, sim3; with the IMU, se3) on the new omni_sim flights urban_loop
# and fast_yaw (physical sensor model on: motion blur, shot + read noise, auto-exposure, vignetting), over seeds
# that no setting was tuned on. Prints the #19 goal table (median and worst seed) and the per-seed rows.
#   usage: omnivo_round2_bench.sh BUILD_DIR [--work DIR] [--seeds "101 102 ..."] [--flights "urban_loop fast_yaw"]
#          [--size PX] [--ideal]
#   BUILD_DIR  the CMake build folder (omni_sim and omnivo_run are found below it; omnivo_vo_cpu too if built,
#              for the thread CPU time per frame of the vision-only runs, which stays meaningful on a loaded machine)
#   --work     sequences and results (default /tmp/omnivo_round2_bench); a sequence is rendered once and reused
#   --seeds    omni_sim seeds (default 101-110: disjoint from the tuning seed 0 and the check seeds 1-3)
#   --size     image size (default 480, as the urban canyon's bench)
#   --ideal    render with omni_sim --ideal (no sensor effects), results in separate folders
# A run whose eval.json (and CPU row, *.cpu) is newer than its sequence's summary.json is reused, not repeated.
# Exit codes: 0 tables printed, 2 bad arguments or a tool missing.
set -euo pipefail

BENCH_NAME=omnivo_round2_bench
# shellcheck source=modules/omnivio/bench/bench_args.sh
source "$(dirname "${BASH_SOURCE[0]}")/bench_args.sh"
[[ $# -ge 1 ]] || die "usage: omnivo_round2_bench.sh BUILD_DIR [--work DIR] [--seeds LIST] [--flights LIST] [--size PX] [--ideal]"
build=$1; shift
work=/tmp/omnivo_round2_bench
seeds="101 102 103 104 105 106 107 108 109 110"
flights="urban_loop fast_yaw"
size=480
ideal=""
while [[ $# -gt 0 ]]; do
  case $1 in
    --work) work=${2:?--work needs a folder}; shift 2 ;;
    --seeds) seeds=${2:?--seeds needs a list}; shift 2 ;;
    --flights) flights=${2:?--flights needs a list}; shift 2 ;;
    --size) size=${2:?--size needs pixels}; shift 2 ;;
    --ideal) ideal=--ideal; shift ;;
    *) die "unknown argument '$1'" ;;
  esac
done
[[ $size =~ ^[0-9]+$ ]] || die "--size must be a number of pixels, got '$size'"
# shellcheck disable=SC2086  # a list of seeds
check_seeds $seeds
for f in $flights; do [[ $f == urban_loop || $f == fast_yaw ]] || die "--flights: urban_loop or fast_yaw, got '$f'"; done
sim=$(tool "$build" omni_sim); run=$(tool "$build" omnivo_run)
cpu=$(find "$build" -type f -name omnivo_vo_cpu -perm -u+x | head -1)
mkdir -p "$work"
tag=${ideal:+_ideal}

json() { grep -o "\"$2\": [-0-9.e+]*" "$1" | head -1 | awk '{print $2}'; }

render() {  # render FLIGHT SEED -> folder
  local dir=$work/${1}_s${2}_${size}$tag
  if [[ ! -f $dir/summary.json ]]; then
    echo "rendering $dir ..." >&2
    "$sim" --scene "$1" --seed "$2" --size "$size" --out "$dir" --force $ideal >/dev/null 2>"$dir.render.log"
  fi
  echo "$dir"
}

rows=()     # per seed: flight mode seed fd% ate% losses wall_ms cpu_ms
runone() {  # runone FLIGHT SEED MODE ALIGN ARGS...
  local f=$1 seed=$2 mode=$3 align=$4; shift 4
  local seq out
  seq=$(render "$f" "$seed")
  out=$work/out_${f}_s${seed}_${size}${tag}_$mode
  if [[ ! $out/eval.json -nt $seq/summary.json ]]; then
    "$run" --sequence "$seq" --out "$out" --eval --align "$align" --quiet --force "$@" >"$out.log" 2>&1 || true
  fi
  if [[ ! -f $out/eval.json ]]; then
    rows+=("$f $mode $seed fail fail fail fail fail")
    return
  fi
  local e=$out/eval.json path
  path=$(json "$e" path_length_m)
  # Tracking losses: frames whose state turns LOST from another state.
  local losses mean
  losses=$(awk -F, 'NR>1 { lost = ($3 == "LOST" || $3 == "lost"); if (lost && !prev) n++; prev = lost } END { print n + 0 }' "$out/timing.csv")
  mean=$(awk -F, 'NR>1 { n++; s += $14 } END { printf "%.2f", s / n }' "$out/timing.csv")
  local cpums="-"  # thread CPU ms per frame (omnivo_vo_cpu: vision only, inverse; its table row's 4th column)
  if [[ -n $cpu && $mode == vision ]]; then
    [[ $out.cpu -nt $seq/summary.json ]] || "$cpu" --sequence "$seq" --method inverse >"$out.cpu" 2>/dev/null || true
    cpums=$(awk -F'|' '/^\|/ { gsub(/ /, "", $5); v = $5 } END { print v }' "$out.cpu")
    [[ -n $cpums ]] || cpums="-"
  fi
  rows+=("$f $mode $seed $(awk -v d="$(json "$e" final_displacement_pct)" 'BEGIN{printf "%.4f", d}') $(awk -v a="$(json "$e" ate_rmse_m)" -v p="$path" 'BEGIN{printf "%.4f", 100*a/p}') $losses $mean $cpums")
}

for f in $flights; do
  for s in $seeds; do
    runone "$f" "$s" vision sim3 --method inverse
    runone "$f" "$s" imu se3 --method inverse --imu
  done
done

# median and worst (largest) of column C over the rows of FLIGHT MODE; "fail" counts as worst
stat() {
  printf '%s\n' "${rows[@]}" | awk -v f="$1" -v m="$2" -v c="$3" '
    $1 == f && $2 == m { if ($c == "fail") { fail++; next } if ($c == "-") next; v[++n] = $c }
    END {
      if (n == 0) { print (fail ? "all failed" : "-"); exit }
      for (i = 2; i <= n; i++) { x = v[i]; for (j = i - 1; j >= 1 && v[j] > x; j--) v[j + 1] = v[j]; v[j + 1] = x }
      med = (n % 2) ? v[(n + 1) / 2] : 0.5 * (v[n / 2] + v[n / 2 + 1])
      printf "%.3g / %.3g%s", med, v[n], fail ? sprintf(" (%d failed)", fail) : "" }'
}

nseeds=$(wc -w <<<"$seeds")
echo "### Issue #19 baseline on the new flights (${size}x${size}, ${ideal:-sensor model on}, seeds ($nseeds): $seeds)"
echo
echo "Machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), $(uname -sr);" \
     "one core per run (omnivo_run sets cv::setNumThreads(1)); shared with other jobs (load $(cut -d' ' -f1-3 /proc/loadavg))."
echo "Command: $0 $build --work $work --seeds \"$seeds\" --flights \"$flights\" --size $size $ideal"
echo
echo "| flight | mode | final displ. % path (median / worst) | ATE % path (median / worst) | tracking losses (median / worst) | wall ms/frame mean (median / worst seed) | thread CPU ms/frame mean (median / worst seed) |"
echo "|---|---|---|---|---|---|---|"
for f in $flights; do
  for m in vision imu; do
    echo "| $f | $m | $(stat "$f" "$m" 4) | $(stat "$f" "$m" 5) | $(stat "$f" "$m" 6) | $(stat "$f" "$m" 7) | $(stat "$f" "$m" 8) |"
  done
done
echo
echo "Per seed:"
echo
echo "| flight | mode | seed | final displ. % | ATE % | losses | wall ms/frame mean | thread CPU ms/frame mean |"
echo "|---|---|---|---|---|---|---|---|"
printf '%s\n' "${rows[@]}" | awk '{ printf "| %s | %s | %s | %s | %s | %s | %s | %s |\n", $1, $2, $3, $4, $5, $6, $7, $8 }'
echo
echo "Render (omni_sim wall seconds per sequence, both threads):"
for f in $flights; do
  for s in $seeds; do
    d=$work/${f}_s${s}_${size}$tag
    [[ -f $d/summary.json ]] && echo "- $f seed $s: $(json "$d/summary.json" frames) frames, $(json "$d/summary.json" path_length_m) m, $(json "$d/summary.json" wall_time_s) s"
  done
done
