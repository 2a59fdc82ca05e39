#!/usr/bin/env bash
# Sanitizer stage (issue #17): the accuracy tests of every module, built with clang, AddressSanitizer and
# UndefinedBehaviorSanitizer (-fno-sanitize-recover, leak detection on) in the build the fuzz stage uses too
# (scripts/sanitizer_build.sh: configured identically, built once). Fails on any test failure or sanitizer report.
#   SAN_BUILD_DIR (default build-san/)   JOBS (default nproc)
#   SAN_MODULES (default "common epf sec omnicam omnieval omnidata": the modules whose accuracy tests run; "all"
#                builds and runs every module's, about three times the build)
#   SAN_EXCLUDE (ctest -E regex, default: none)
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
JOBS="${JOBS:-$(nproc)}"
"$ROOT/scripts/install_deps.sh"
# shellcheck source=scripts/sanitizer_build.sh
source "$ROOT/scripts/sanitizer_build.sh"
configure_sanitizer_build
modules="${SAN_MODULES:-common epf sec omnicam omnieval omnidata}"
start=$(date +%s)
if [[ $modules == all ]]; then
  cmake --build "$SAN_BUILD_DIR" -j "$JOBS"
  labels="accuracy"
else
  targets=()
  for m in $modules; do
    case $m in
      common) targets+=(test_robovision_common) ;;
      sec) targets+=(opencv_test_sec sec) ;;  # Sec_Tool runs the sec tool
      *) targets+=("opencv_test_$m") ;;
    esac
  done
  cmake --build "$SAN_BUILD_DIR" -j "$JOBS" --target "${targets[@]}"
  labels="^($(echo "$modules" | tr ' ' '|'))\$"
fi
built=$(date +%s)
# the gtest cases of those modules (the tool runs of CTest need tools this stage does not build)
ctest_args=(--test-dir "$SAN_BUILD_DIR" -j "$JOBS" --output-on-failure --timeout 1200 -L "$labels" -E "_tool_|cpu_variant")
[[ -n ${SAN_EXCLUDE:-} ]] && ctest_args+=(-E "_tool_|cpu_variant|$SAN_EXCLUDE")
status=0
ctest "${ctest_args[@]}" || status=$?
echo "run_sanitizers: modules $modules; build $((built - start)) s, tests $(($(date +%s) - built)) s (ASan + UBSan, clang $(clang++ --version | head -1 | grep -o '[0-9][0-9.]*' | head -1))"
exit $status
