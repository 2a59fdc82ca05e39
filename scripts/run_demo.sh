#!/usr/bin/env bash
# First set-up command of the README: installs the dependencies, builds, and runs the main job on the
# bundled data: the bundled photos are corrupted with the thesis 2.3.3 noise protocol, denoised with
# cv::epf (default mode, d = 9, tau = 20) and written with a PSNR table.
#   BUILD_DIR (default build/)   OUT_DIR (default out/demo; replaced on every run, it is ours)
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD_DIR="${BUILD_DIR:-$ROOT/build}"
OUT_DIR="${OUT_DIR:-$ROOT/out/demo}"
"$ROOT/scripts/install_deps.sh"
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$ROOT}"   # cache hits across clones in other folders
cmake -S "$ROOT" -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release
cmake --build "$BUILD_DIR" -j "$(nproc)" --target epf_denoise_folder epf_quality_2d
mkdir -p "$OUT_DIR"
"$BUILD_DIR/bin/epf_denoise_folder" --in "$ROOT/data/epf/images" --out "$OUT_DIR/denoised" \
    --add-noise --csv "$OUT_DIR/psnr.csv" --force
echo
echo "PSNR of the same images, every filter side by side (thesis 2.3.3 protocol):"
"$BUILD_DIR/bin/epf_quality_2d" --data "$ROOT/data/epf/images" --images apple,building,butterfly,fruits,home \
    --no-table2 --out "$OUT_DIR/crops" | tee "$OUT_DIR/psnr_table.md"
echo
echo "Results: $OUT_DIR/denoised (PNG), $OUT_DIR/psnr.csv, $OUT_DIR/psnr_table.md, $OUT_DIR/crops"
