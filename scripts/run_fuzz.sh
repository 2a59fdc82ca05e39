#!/usr/bin/env bash
# Fuzzing stage (issue #17): builds every fuzz/ target with clang's libFuzzer plus AddressSanitizer and
# UndefinedBehaviorSanitizer (-fno-sanitize-recover) in the sanitizer build (scripts/sanitizer_build.sh), replays the regression inputs, then
# fuzzes each target for FUZZ_SECONDS from its seed corpus (fuzz/corpus/; new inputs go to the build folder,
# the repository's corpus is never written). Fails on any crash, leak, timeout, out-of-memory or sanitizer
# report, and prints a Markdown table: target, seconds, executions, corpus size, result.
#   SAN_BUILD_DIR (default build-san/)   FUZZ_SECONDS (default 10; CI: scripts/run_tests.sh)   JOBS (default nproc)
#   FUZZ_TARGETS   (default: all; space-separated names, e.g. "sec_scene sec_plan")
#   FUZZ_SEED      (default 1: libFuzzer's mutation sequence is fixed, so a run repeats the one measured here;
#                   0 lets libFuzzer pick a new seed every run, for longer local runs)
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
SECONDS_EACH="${FUZZ_SECONDS:-10}"
JOBS="${JOBS:-$(nproc)}"
[[ $SECONDS_EACH =~ ^[0-9]+$ && $SECONDS_EACH -ge 1 ]] || { echo "run_fuzz: FUZZ_SECONDS must be >= 1" >&2; exit 2; }

"$ROOT/scripts/install_deps.sh"
# shellcheck source=scripts/sanitizer_build.sh
source "$ROOT/scripts/sanitizer_build.sh"  # the build run_sanitizers.sh uses too
BUILD_DIR="$SAN_BUILD_DIR"
configure_sanitizer_build
list="$BUILD_DIR/fuzz/targets.txt"
[[ -f $list ]] || { echo "run_fuzz: no $list (configure did not list the fuzz targets)" >&2; exit 1; }

names=()
while read -r name exe corpus regressions; do
  [[ -n ${name:-} ]] || continue
  if [[ -n ${FUZZ_TARGETS:-} && " $FUZZ_TARGETS " != *" $name "* ]]; then continue; fi
  names+=("$name")
done <"$list"
[[ ${#names[@]} -gt 0 ]] || { echo "run_fuzz: no target selected" >&2; exit 2; }
build_start=$(date +%s)
cmake --build "$BUILD_DIR" -j "$JOBS" --target "${names[@]/#/fuzz_}"
fuzz_start=$(date +%s)

failed=0
rows=()
while read -r name exe corpus regressions; do
  [[ " ${names[*]} " == *" $name "* ]] || continue
  work="$BUILD_DIR/fuzz/work/$name"
  artifacts="$BUILD_DIR/fuzz/artifacts/$name"
  rm -rf "$artifacts"
  mkdir -p "$work" "$artifacts"
  log="$BUILD_DIR/fuzz/$name.log"
  status=ok
  if [[ -d $regressions ]] && ls "$regressions"/* >/dev/null 2>&1; then
    "$exe" -runs=0 "$regressions"/* >"$log.regressions" 2>&1 || status="regression failed ($log.regressions)"
  fi
  if [[ $status == ok ]]; then
    "$exe" -seed="${FUZZ_SEED:-1}" -max_total_time="$SECONDS_EACH" -timeout=10 -rss_limit_mb=2048 -max_len=8192 -print_final_stats=1 \
           -artifact_prefix="$artifacts/" "$work" "$corpus" >"$log" 2>&1 || status="FAILED: $(ls "$artifacts" | head -1) ($log)"
  fi
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" 2>/dev/null | awk '{print $2}' | tail -1)
  units=$(ls "$work" | wc -l)
  rows+=("| $name | $SECONDS_EACH | ${execs:-0} | $units | $status |")
  [[ $status == ok ]] || failed=1
done <"$list"

echo
echo "Fuzzing: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), $(clang++ --version | head -1);"
echo "command: FUZZ_SECONDS=$SECONDS_EACH scripts/run_fuzz.sh (ASan + UBSan, -fno-sanitize-recover)"
echo "time: build $((fuzz_start - build_start)) s, ${#names[@]} targets fuzzed in $(($(date +%s) - fuzz_start)) s"
echo
echo "| target | seconds | executions | new corpus inputs | result |"
echo "|---|---|---|---|---|"
printf '%s\n' "${rows[@]}"
if [[ $failed != 0 ]]; then
  echo "run_fuzz: a target failed; its input is in $BUILD_DIR/fuzz/artifacts/<target>/ (copy it to fuzz/regressions/<target>/ once fixed)" >&2
  exit 1
fi
