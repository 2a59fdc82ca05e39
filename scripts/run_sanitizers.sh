#!/usr/bin/env bash
# Sanitizer stage (issue #17): the whole test suite of every module and app, built with clang, AddressSanitizer
# and UndefinedBehaviorSanitizer (-fno-sanitize-recover, leak detection on) in the build the fuzz stage uses too
# (scripts/sanitizer_build.sh: configured identically, built once). Fails on any test failure or sanitizer report.
# With SAN_MODULES=all it builds the whole sanitizer tree (libraries, tools, apps, tests, the fuzz programs the next
# stage runs; no perf tests, bench programs, samples, Python or ROS) and runs every CTest entry of it: the
# GoogleTest cases, the tool runs (exit codes, bad input, interrupted runs, smoke runs of the apps) and the fuzz
# regression replays, except
#   - label goals: the odometry goals on full-resolution rendered flights (test/goals), an accuracy-figure guard
#     that runs the same code as the smaller tests; about 8 min in the Release build, several times that here;
#   - label install: builds a user project against a fresh install (packaging, not our code's behaviour);
#   - *_cpu_variant_isolation: reads the library's symbol table, which the sanitizers' instrumentation changes.
# Third-party reports are suppressed (scripts/asan.supp, lsan.supp, ubsan.supp; each entry with its reason).
#   SAN_BUILD_DIR (default build-san/)   JOBS (default nproc)
#   SAN_MODULES (default "common epf sec omnicam omnieval omnidata omnisim omnivio": the GoogleTest cases of these
#                modules alone are built and run (no tool runs): what .ci/run can afford; "all": the whole tree as
#                described above, about 35 min cold by estimate, which would take the cold .ci/run past 60 min)
#   SAN_EXCLUDE (ctest -E regex, added to the exclusions above; default: none)
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
JOBS="${JOBS:-$(nproc)}"
"$ROOT/scripts/install_deps.sh"
# shellcheck source=scripts/sanitizer_build.sh
source "$ROOT/scripts/sanitizer_build.sh"
configure_sanitizer_build
modules="${SAN_MODULES:-common epf sec omnicam omnieval omnidata omnisim omnivio}"
exclude="cpu_variant_isolation${SAN_EXCLUDE:+|$SAN_EXCLUDE}"
start=$(date +%s)
if [[ $modules == all ]]; then
  cmake --build "$SAN_BUILD_DIR" -j "$JOBS"
  selection=()
  skipped_labels="goals|install"
else
  targets=()
  for m in $modules; do
    case $m in
      common) targets+=(test_robovision_common opencv_test_ts) ;;
      sec) targets+=(opencv_test_sec sec) ;;  # Sec_Tool runs the sec tool
      flypi | wheelpi | arm) targets+=("test_$m") ;;
      *) targets+=("opencv_test_$m") ;;
    esac
  done
  cmake --build "$SAN_BUILD_DIR" -j "$JOBS" --target "${targets[@]}"
  # the GoogleTest cases of those modules (the tool runs of CTest need programs this selection does not build)
  selection=(-L "^($(echo "$modules" | tr ' ' '|'))\$" -L accuracy)
  skipped_labels=""
  exclude="_tool_|$exclude"
fi
built=$(date +%s)
status=0
ctest_run() { ctest --test-dir "$SAN_BUILD_DIR" -j "$JOBS" --output-on-failure --timeout 1200 -E "$exclude" "$@"; }
# PCL (secperc, and the arm app that perceives through it) is built by Debian as C++14, our code as C++17: there
# Eigen's EIGEN_MAKE_ALIGNED_OPERATOR_NEW is empty, so the copy of a PCL template instantiated in our program
# (shared_ptr<pcl::PointCloud>'s deleter) frees with operator delete what PCL's own class operator new took with
# malloc. Both are glibc's malloc/free here, so it is harmless, but ASan reports it (alloc-dealloc-mismatch) and
# clang 14 cannot suppress that by stack: those two labels alone run with the check off; everything else keeps it.
ctest_run "${selection[@]}" -LE "^(${skipped_labels:+$skipped_labels|}secperc|arm)\$" || status=$?
ASAN_OPTIONS="$ASAN_OPTIONS:alloc_dealloc_mismatch=0" ctest_run "${selection[@]}" -L "^(secperc|arm)\$" || status=$?
echo "run_sanitizers: modules $modules; build $((built - start)) s, tests $(($(date +%s) - built)) s (ASan + UBSan, clang $(clang++ --version | head -1 | grep -o '[0-9][0-9.]*' | head -1))"
exit $status
