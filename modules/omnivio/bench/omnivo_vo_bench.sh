#!/usr/bin/env bash
# Accuracy and speed benchmark of the omni VO (issue #5): renders the three omni_sim flights (cached), runs
# omnivo_run with both thesis formulations, the frame-to-frame baseline and the IMU fusion, and prints Markdown
# tables (accuracy per flight and method, per-stage timing like thesis Table 2.6, a features x window sweep).
#   usage: omnivo_vo_bench.sh BUILD_DIR [WORK_DIR] [--quick]
#   BUILD_DIR  the CMake build folder (omni_sim, omnivo_run, traj_eval are found below it)
#   WORK_DIR   where sequences and results go (default /tmp/omnivo_vo_bench); sequences are rendered once
#   --quick    only the indoor flight and no sweep
# Seeds: omni_sim --seed 0 (scene, sensor noise and the "good" IMU preset), fixed; the seed check renders the
# urban canyon and the office flight once more with --seed 1, and the office flight with --seed 2 and 3.
set -euo pipefail

die() { echo "omnivo_vo_bench: $*" >&2; exit 2; }
[[ $# -ge 1 ]] || die "usage: omnivo_vo_bench.sh BUILD_DIR [WORK_DIR] [--quick]"
build=$1; shift
work=/tmp/omnivo_vo_bench
quick=0
for a in "$@"; do
  if [[ $a == --quick ]]; then quick=1; else work=$a; fi
done
tool() { local t; t=$(find "$build" -type f -name "$1" -perm -u+x | head -1); [[ -n $t ]] || die "no $1 below $build"; echo "$t"; }
sim=$(tool omni_sim); run=$(tool omnivo_run); evaltool=$(tool traj_eval)
mkdir -p "$work"

flights=(urban_canyon indoor office_eight)
[[ $quick == 1 ]] && flights=(indoor)

render() {  # render FLIGHT [SEED] once (480x480, 2x2 supersampling, IMU preset good; seed 0 unless given)
  local f=$1 seed=${2:-0} dir=$1
  [[ $seed != 0 ]] && dir=${f}_seed$seed
  if [[ ! -f $work/$dir/info/images.txt ]]; then
    echo "rendering $dir ..." >&2
    "$sim" --scene "$f" --out "$work/$dir" --seed "$seed" --force >/dev/null 2>"$work/$dir.render.log"
  fi
}

json() {  # json FILE KEY -> first numeric value of KEY
  grep -o "\"$2\": [-0-9.e+]*" "$1" | head -1 | awk '{print $2}'
}
rpe10() { grep -o '"trans_mean_pct": [-0-9.e+]*' "$1" | head -1 | awk '{print $2}'; }

timing() {  # timing CSV -> "mean p99 features flow motion depth fusion" over all frames
  local p99
  p99=$(awk -F, 'NR>1 {print $14}' "$1" | sort -g | awk '{v[NR]=$1} END {i=int(0.99*NR+0.999); if (i<1) i=1; print v[i]}')
  awk -F, -v p99="$p99" 'NR>1 { n++; f+=$9; fl+=$10; m+=$11; d+=$12; fu+=$13; s+=$14 }
           END { printf "%.2f %.2f %.2f %.2f %.2f %.2f %.2f", s/n, p99, f/n, fl/n, m/n, d/n, fu/n }' "$1"
}

machine() {
  echo "Machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), $(uname -sr);" \
       "one core per run (omnivo_run sets cv::setNumThreads(1)); command: $0 $build $work"
}

results=()
runone() {  # runone FLIGHT LABEL ALIGN ARGS...
  local f=$1 label=$2 align=$3; shift 3
  local out=$work/out_${f}_${label}
  "$run" --sequence "$work/$f" --out "$out" --eval --align "$align" --quiet --force "$@" >"$out.log" 2>&1 || true
  if [[ ! -f $out/eval.json ]]; then
    results+=("| $f | $label | $align | failed: $(tail -1 "$out.log") | | | | | | |")
    return
  fi
  local e=$out/eval.json
  read -r mean p99 _ <<<"$(timing "$out/timing.csv")"
  local path fd
  path=$(json "$e" path_length_m); fd=$(json "$e" final_displacement_m)
  results+=("$(printf '| %s | %s | %s | %.3f | %.2f | %.3f | %.2f | %.2f | %+.4f | %.2f / %.2f |' "$f" "$label" "$align" \
      "$(json "$e" ate_rmse_m)" "$(awk -v a="$(json "$e" ate_rmse_m)" -v p="$path" 'BEGIN{print 100*a/p}')" "$fd" \
      "$(json "$e" final_displacement_pct)" "$(rpe10 "$e")" "$(json "$e" scale_error)" "$mean" "$p99")")
}

for f in "${flights[@]}"; do
  render "$f"
  runone "$f" inverse sim3 --method inverse
  runone "$f" forward sim3 --method forward
  runone "$f" frame-to-frame sim3 --method frame-to-frame
  runone "$f" inverse+imu se3 --method inverse --imu
  runone "$f" forward+imu se3 --method forward --imu
  runone "$f" inverse-hand-on sim3 --method inverse --hand-on-anchors
  runone "$f" inverse-n6 sim3 --method inverse --refine-keyframes 0 --anchor-ray exact
  runone "$f" inverse+imu-absolute se3 --method inverse --imu --absolute-vision-updates
  "$evaltool" --gt "$work/$f/stamped_groundtruth.txt" \
      --est "$work/out_${f}_inverse/stamped_traj_estimate.txt" --label inverse \
      --est "$work/out_${f}_forward/stamped_traj_estimate.txt" --label forward \
      --est "$work/out_${f}_frame-to-frame/stamped_traj_estimate.txt" --label frame-to-frame \
      --align sim3 --plot "$work/$f.png" --force >/dev/null 2>&1 || true
done

echo "### Accuracy (rendered flights, 480x480)"
echo
machine
echo
echo "| flight | method | align | ATE RMSE (m) | ATE (% path) | final displ. (m) | final displ. (% path) | RPE 10 % (mean %) | scale error | ms/frame mean / p99 |"
echo "|---|---|---|---|---|---|---|---|---|---|"
printf '%s\n' "${results[@]}"
echo
echo "Trajectory plots: $work/<flight>.png (x-y and errors over time of the vision-only methods)."
echo

echo "### Per-stage time (ms per frame, mean over all frames; thesis Table 2.6 stages)"
echo
echo "| flight | method | features | flow | motion + depth (solve) | depth (triangulation, window, cloud) | fusion | total mean | total p99 |"
echo "|---|---|---|---|---|---|---|---|---|"
for f in "${flights[@]}"; do
  for label in inverse forward frame-to-frame inverse+imu; do
    csv=$work/out_${f}_${label}/timing.csv
    [[ -f $csv ]] || continue
    read -r mean p99 fe fl mo de fu <<<"$(timing "$csv")"
    echo "| $f | $label | $fe | $fl | $mo | $de | $fu | $mean | $p99 |"
  done
done
echo

[[ $quick == 1 ]] && exit 0
# The same defaults on a second rendering (seed 1: other textures, sensor noise and IMU noise): how much of the
# seed-0 numbers is the configuration and how much the particular flight.
results=()
render urban_canyon 1
render office_eight 1
runone urban_canyon_seed1 inverse sim3 --method inverse
runone urban_canyon_seed1 inverse-hand-on sim3 --method inverse --hand-on-anchors
runone urban_canyon_seed1 inverse-n6 sim3 --method inverse --refine-keyframes 0 --anchor-ray exact
runone urban_canyon_seed1 forward sim3 --method forward
runone office_eight_seed1 inverse+imu se3 --method inverse --imu
runone office_eight_seed1 inverse-hand-on+imu se3 --method inverse --imu --hand-on-anchors
runone office_eight_seed1 inverse+imu-absolute se3 --method inverse --imu --absolute-vision-updates
runone urban_canyon_seed1 inverse+imu se3 --method inverse --imu
# The IMU goal sits close to the spread between renderings: two more office flights.
for seed in 2 3; do
  render office_eight $seed
  runone office_eight_seed$seed inverse+imu se3 --method inverse --imu
  runone office_eight_seed$seed inverse+imu-absolute se3 --method inverse --imu --absolute-vision-updates
done
echo "### Seed check (omni_sim --seed 1, 2, 3; defaults)"
echo
echo "| flight | method | align | ATE RMSE (m) | ATE (% path) | final displ. (m) | final displ. (% path) | RPE 10 % (mean %) | scale error | ms/frame mean / p99 |"
echo "|---|---|---|---|---|---|---|---|---|---|"
printf '%s\n' "${results[@]}"
echo

echo "### Cost drivers: features x window length L (indoor, inverse, vision only)"
echo
echo "| max features | L | ms/frame mean | p99 | motion ms | ATE (% path) | final displ. (% path) |"
echo "|---|---|---|---|---|---|---|"
for n in 80 160 240; do
  for L in 4 6 10 14; do
    out=$work/sweep_${n}_$L
    "$run" --sequence "$work/indoor" --out "$out" --eval --quiet --force --features $n --window $L >"$out.log" 2>&1 || true
    [[ -f $out/eval.json ]] || { echo "| $n | $L | failed | | | | |"; continue; }
    read -r mean p99 _ _ mo _ _ <<<"$(timing "$out/timing.csv")"
    echo "| $n | $L | $mean | $p99 | $mo | $(awk -v a="$(json "$out/eval.json" ate_rmse_m)" -v p="$(json "$out/eval.json" path_length_m)" 'BEGIN{printf "%.2f", 100*a/p}') | $(printf '%.2f' "$(json "$out/eval.json" final_displacement_pct)") |"
  done
done
