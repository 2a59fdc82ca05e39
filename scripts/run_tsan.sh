#!/usr/bin/env bash
# ThreadSanitizer stage (issue #17): the accuracy tests of the modules that run code on several threads
# (cv::parallel_for_ in epf's slabs, omnicam's batch projection, omnisim's renderer, secperc's pipeline), built
# with clang -fsanitize=thread. OpenCV's TBB backend is swapped for an instrumented std::thread one in the tests
# (modules/ts/src/thread_parallel_backend.cpp), so TSan sees how the workers synchronise. Fails on any test
# failure or race report (halt_on_error). Suppressions, third-party code only: scripts/tsan.supp.
#   TSAN_BUILD_DIR (default build-tsan/)   JOBS (default nproc)
#   TSAN_MODULES (default "epf omnicam omnisim secperc")
#   TSAN_TESTS (ctest -R regex; default: the tests that run parallel loops on several slabs, views or clusters;
#               "all" runs every accuracy test of those modules, about 10 min of TSan time on two cores)
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
JOBS="${JOBS:-$(nproc)}"
BUILD="${TSAN_BUILD_DIR:-$ROOT/build-tsan}"
modules="${TSAN_MODULES:-epf omnicam omnisim secperc}"
export CCACHE_DIR="${CCACHE_DIR:-$HOME/.ccache}"
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$ROOT}"
export CCACHE_NOHASHDIR="${CCACHE_NOHASHDIR:-1}"  # -g would hash the build folder; CI clones afresh each time
export TSAN_OPTIONS="${TSAN_OPTIONS:-halt_on_error=1:second_deadlock_stack=1:suppressions=$ROOT/scripts/tsan.supp}"
start=$(date +%s)
mkdir -p "$BUILD"
cmake -S "$ROOT" -B "$BUILD" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DRV_SANITIZE=thread \
      -DBUILD_TESTS=ON -DBUILD_PERF_TESTS=OFF -DBUILD_BENCH=OFF -DBUILD_SAMPLES=OFF -DBUILD_PYTHON=OFF \
      >"$BUILD/configure.log" 2>&1 ||
  { tail -20 "$BUILD/configure.log" >&2; echo "run_tsan: configure failed" >&2; exit 1; }
targets=(opencv_test_ts)
for m in $modules; do targets+=("opencv_test_$m"); done
cmake --build "$BUILD" -j "$JOBS" --target "${targets[@]}"
built=$(date +%s)
labels="^($(echo "$modules" | tr ' ' '|'))\$"
# The multi-threaded tests: epf's thread-count and many-slab cases, every projection/rendering test of omnicam
# and omnisim, secperc's pipeline, segmentation and renderer, and the backend's own test.
tests="${TSAN_TESTS:-Epf_Threads|Epf_Reference\.large_image_many_slabs|Epf_Reference\.four_dims|Omnicam_|Omnisim_Renderer|Omnisim_CalibrationTarget|Secperc_Pipeline|Secperc_Segmentation|Secperc_Renderer|Ts_ThreadParallelBackend}"
ctest_args=(--test-dir "$BUILD" -j "$JOBS" --output-on-failure --timeout 1200 -E "_tool_|CpuVariant|Tools")
[[ $tests == all ]] && ctest_args+=(-L "$labels|^common\$") || ctest_args+=(-R "$tests")
status=0
ctest "${ctest_args[@]}" || status=$?
echo "run_tsan: modules $modules; build $((built - start)) s, tests $(($(date +%s) - built)) s (ThreadSanitizer, clang $(clang++ --version | head -1 | grep -o '[0-9][0-9.]*' | head -1))"
exit $status
