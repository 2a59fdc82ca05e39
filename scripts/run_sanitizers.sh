#!/usr/bin/env bash
# Sanitizer stage (issue #17): the accuracy tests of every module, built with clang, AddressSanitizer and
# UndefinedBehaviorSanitizer (-fno-sanitize-recover, leak detection on) in the build the fuzz stage uses too
# (scripts/sanitizer_build.sh: configured identically, built once). Fails on any test failure or sanitizer report.
#   SAN_BUILD_DIR (default build-san/)   JOBS (default nproc)
#   SAN_TESTS (ctest -L regex, default accuracy)   SAN_EXCLUDE (ctest -E regex, default: none)
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
JOBS="${JOBS:-$(nproc)}"
"$ROOT/scripts/install_deps.sh"
# shellcheck source=scripts/sanitizer_build.sh
source "$ROOT/scripts/sanitizer_build.sh"
configure_sanitizer_build
start=$(date +%s)
cmake --build "$SAN_BUILD_DIR" -j "$JOBS"
built=$(date +%s)
ctest_args=(--test-dir "$SAN_BUILD_DIR" -j "$JOBS" --output-on-failure --timeout 1200 -L "${SAN_TESTS:-accuracy}")
[[ -n ${SAN_EXCLUDE:-} ]] && ctest_args+=(-E "$SAN_EXCLUDE")
status=0
ctest "${ctest_args[@]}" || status=$?
echo "run_sanitizers: build $((built - start)) s, tests $(($(date +%s) - built)) s (ASan + UBSan, clang $(clang++ --version | head -1 | grep -o '[0-9][0-9.]*' | head -1))"
exit $status
