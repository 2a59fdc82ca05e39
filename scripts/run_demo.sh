#!/usr/bin/env bash
# First set-up command of the README: installs the dependencies, builds, and shows the whole system on
# bundled or generated data (a few minutes after the build), writing everything below OUT_DIR:
#   1. perception: the bundled photos corrupted with the thesis 2.3.3 noise protocol, denoised with cv::epf,
#      with a PSNR table of every filter side by side;
#   2. action, mobile robot: a FlyPi closed-loop flight of the office figure-of-eight (the quadrotor model flown
#      by the PID controller on the estimated pose: rendered omni camera + IMU -> causal EPF -> VO + EKF), with
#      its trajectory plot and error report;
#   3. action, manipulation: the SEC plan of thesis scenario 2 (pick and place) with its picture.
#   BUILD_DIR (default build/)   OUT_DIR (default out/demo; replaced on every run, it is ours)
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD_DIR="${BUILD_DIR:-$ROOT/build}"
OUT_DIR="${OUT_DIR:-$ROOT/out/demo}"
"$ROOT/scripts/install_deps.sh"
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$ROOT}"   # cache hits across clones in other folders
cmake -S "$ROOT" -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release
cmake --build "$BUILD_DIR" -j "$(nproc)" --target epf_denoise_folder epf_quality_2d flypi sec
# the built program, not the copy the install test puts below test/install_test
tool() { find "$BUILD_DIR" -path "*/install_test" -prune -o -name "$1" -type f -executable -print -quit; }
rm -rf "$OUT_DIR"
mkdir -p "$OUT_DIR"

echo "== 1. cv::epf on the bundled photos"
"$(tool epf_denoise_folder)" --in "$ROOT/data/epf/images" --out "$OUT_DIR/epf/denoised" \
    --add-noise --csv "$OUT_DIR/epf/psnr.csv" --force
echo
echo "PSNR of the same images, every filter side by side (thesis 2.3.3 protocol):"
"$(tool epf_quality_2d)" --data "$ROOT/data/epf/images" --images apple,building,butterfly,fruits,home \
    --no-table2 --out "$OUT_DIR/epf/crops" | tee "$OUT_DIR/epf/psnr_table.md"

echo
echo "== 2. FlyPi: the office figure-of-eight flown in closed loop on the estimated pose (320 x 320 images)"
"$(tool flypi)" --simulate --mission "$ROOT/data/apps/flypi/office_eight.yaml" \
    --config "$ROOT/data/apps/flypi/bench_320.yaml" --seed 1 --out "$OUT_DIR/flypi" | tee "$OUT_DIR/flypi.txt"

echo
echo "== 3. cv::sec: thesis scenario 2, move the cutting board onto the plate (the apples must go first)"
mkdir -p "$OUT_DIR/sec"
SEC_DATA_DIR="$ROOT/data/sec" "$(tool sec)" plan --scene "$ROOT/data/sec/scenario2_pick_and_place.yml" \
    --goal "pick_and_place cutting_board plate" | tee "$OUT_DIR/sec/plan.txt"
SEC_DATA_DIR="$ROOT/data/sec" "$(tool sec)" draw --scene "$ROOT/data/sec/scenario2_pick_and_place.yml" \
    --main cutting_board --goal "pick_and_place cutting_board plate" --out "$OUT_DIR/sec/plan.png"

echo
echo "Results:"
echo "  $OUT_DIR/epf/denoised (PNG), $OUT_DIR/epf/psnr.csv, $OUT_DIR/epf/psnr_table.md, $OUT_DIR/epf/crops"
echo "  $OUT_DIR/flypi/trajectory.png, eval.json, trajectory.txt, timing.csv, cloud.ply; $OUT_DIR/flypi.txt"
echo "  $OUT_DIR/sec/plan.txt, $OUT_DIR/sec/plan.png"
