#!/usr/bin/env bash
# Draws the figures of the omni modules' READMEs from a build: the three seed-0 flights of the goals (rendered
# by test/goals/vo_goal.sh, reused if ctest -L goals has rendered them) through omnivo_run, then traj_eval's
# plots and the omni_vo_folder sample's track picture. Writes doc/images/omni_*.png.
#   scripts/make_omni_figures.sh [BUILD_DIR]      (default build/; needs omni_sim, omnivo_run, traj_eval,
#                                                  omni_vo_folder built; a few minutes of CPU for the urban flight)
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="$(cd "${1:-$ROOT/build}" && pwd)"
find_tool() { find "$BUILD" -path "*/install_test" -prune -o -name "$1" -type f -executable -print -quit; }
SIM=$(find_tool omni_sim) RUN=$(find_tool omnivo_run) EVAL=$(find_tool traj_eval) SAMPLE=$(find_tool omni_vo_folder)
for t in "$SIM" "$RUN" "$EVAL" "$SAMPLE"; do
  [[ -n $t ]] || { echo "make_omni_figures: build omni_sim, omnivo_run, traj_eval and omni_vo_folder first" >&2; exit 2; }
done
SEQS="$BUILD/test/goals"
WORK="$BUILD/omni_figures"
IMAGES="$ROOT/doc/images"
mkdir -p "$SEQS" "$WORK" "$IMAGES"
for scene in office_eight indoor urban_canyon; do
  bash "$ROOT/test/goals/vo_goal.sh" render --sim "$SIM" --out "$SEQS/$scene" --scene "$scene" --seed 0
done

vo() {  # vo <scene> <name> <omnivo_run options...>
  local scene=$1 name=$2; shift 2
  "$RUN" --sequence "$SEQS/$scene" --out "$WORK/${scene}_$name" --force --quiet "$@" >"$WORK/${scene}_$name.log"
}
vo office_eight inverse+imu --imu
vo office_eight forward+imu --imu --method forward
vo indoor inverse
vo indoor forward --method forward
vo urban_canyon inverse
vo urban_canyon forward --method forward

plot() {  # plot <scene> <align> <name>...: top view + errors over time, and error over distance
  local scene=$1 align=$2; shift 2
  local args=()
  for n in "$@"; do args+=(--est "$WORK/${scene}_$n/stamped_traj_estimate.txt" --label "$n"); done
  "$EVAL" --gt "$SEQS/$scene/stamped_groundtruth.txt" "${args[@]}" --align "$align" --force \
    --plot "$IMAGES/omni_traj_$scene.png" --plot-distance "$IMAGES/omni_error_distance_$scene.png" \
    | tee "$WORK/${scene}_eval.txt"
}
plot office_eight se3 inverse+imu forward+imu  # metric: aligned without scale
plot indoor sim3 inverse forward
plot urban_canyon sim3 inverse forward

# An office frame with the live tracks and their history (frame 150: the figure-of-eight's first turn).
rm -f "$WORK/office_tracks_traj.txt"
"$SAMPLE" --images="$SEQS/office_eight/data/img" --calibration="$SEQS/office_eight/calib_results.txt" \
  --out="$WORK/office_tracks_traj.txt" --tracks="$IMAGES/omni_tracks_office.png" --tracks-frame=150 >/dev/null
echo "make_omni_figures: wrote $(ls "$IMAGES"/omni_*.png | wc -l) figures to $IMAGES"
