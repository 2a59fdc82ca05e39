#!/usr/bin/env bash
# Second set-up command of the README: installs the dependencies, builds everything once (ccache) and
# runs the whole test suite (accuracy tests, perf smoke runs, bench/sample smoke runs, install test, Python
# tests, the odometry goals on rendered flights, the apps, the ROS 1 node tests under a private rosmaster),
# then every test source compiled against OpenCV's real opencv_ts headers (check_opencv_tree.sh --ts-syntax;
# RV_REAL_TS=0 skips it), then the sanitizer stage (scripts/run_sanitizers.sh: the tests of seven modules under
# clang ASan + UBSan, SAN_MODULES=all for everything; RV_SANITIZERS=0 skips it) and the fuzzing stage
# in the same sanitizer build (scripts/run_fuzz.sh, FUZZ_SECONDS per target; RV_FUZZ=0 skips it).
#   BUILD_DIR (default build/)   JOBS (default nproc)   FUZZ_SECONDS (default 10: 18 targets)
#   RV_REAL_TS, RV_SANITIZERS, RV_FUZZ, RV_TSAN (default 1)
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD_DIR="${BUILD_DIR:-$ROOT/build}"
JOBS="${JOBS:-$(nproc)}"
"$ROOT/scripts/install_deps.sh"
"$ROOT/scripts/check_format.sh"  # the house style (.clang-format), before spending time on a build
export CCACHE_DIR="${CCACHE_DIR:-$HOME/.ccache}"
# Paths below the checkout hash as relative ones, so a fresh clone in another folder (CI) hits the cache too.
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$ROOT}"
cmake -S "$ROOT" -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release -DWITH_ROS=ON
cmake --build "$BUILD_DIR" -j "$JOBS"
ctest --test-dir "$BUILD_DIR" -j "$JOBS" --output-on-failure --timeout 600
if [[ ${RV_REAL_TS:-1} != 0 ]]; then
  "$ROOT/scripts/check_opencv_tree.sh" --ts-syntax "$BUILD_DIR"
fi
if [[ ${RV_SANITIZERS:-1} != 0 ]]; then
  "$ROOT/scripts/run_sanitizers.sh"
fi
if [[ ${RV_FUZZ:-1} != 0 ]]; then
  FUZZ_SECONDS="${FUZZ_SECONDS:-10}" "$ROOT/scripts/run_fuzz.sh"
fi
if [[ ${RV_TSAN:-1} != 0 ]]; then
  "$ROOT/scripts/run_tsan.sh"
fi
