#!/usr/bin/env bash
# CTest helper (issue #17, safe outputs): runs a long command, sends it SIGINT once its first output file
# exists, and checks that it stopped cleanly: exit code 130, no temporary ".part" file left, every PNG written
# complete (ends with its IEND chunk; all of --watch, recursively), and the files named after --expect present.
#   test_stop_signal.sh [--copies N SRC DIR] --watch DIR [--expect FILE]... -- COMMAND [ARGS...]
# --copies makes DIR afresh with N symbolic links to SRC (a long input for the command); --watch is emptied.
set -uo pipefail
watch="" expect=()
while [ $# -gt 0 ]; do
  case "$1" in
    --watch) watch=$2; shift 2 ;;
    --expect) expect+=("$2"); shift 2 ;;
    --copies)
      rm -rf "$4" && mkdir -p "$4" || exit 2
      src=$(realpath "$3") || exit 2
      for i in $(seq -w 1 "$2"); do ln -s "$src" "$4/frame_$i.${3##*.}"; done
      shift 4 ;;
    --) shift; break ;;
    *) echo "test_stop_signal: unknown option $1" >&2; exit 2 ;;
  esac
done
[ -n "$watch" ] && [ $# -gt 0 ] || { echo "test_stop_signal: usage: --watch DIR [--expect FILE]... -- COMMAND" >&2; exit 2; }

rm -rf "$watch" "${expect[@]}"
"$@" >"$watch.stdout" 2>"$watch.stderr" &
pid=$!
for _ in $(seq 1 6000); do  # up to 60 s for the first output
  if [ -n "$(find "$watch" -name '*.png' ! -name '*.part.png' -print -quit 2>/dev/null)" ] ||
     ! kill -0 "$pid" 2>/dev/null; then break; fi
  sleep 0.01
done
kill -INT "$pid" 2>/dev/null
wait "$pid"
rc=$?
fail() { echo "test_stop_signal: $*" >&2; cat "$watch.stderr" >&2; exit 1; }
[ "$rc" -eq 130 ] || fail "exit code $rc, expected 130 (the run was not interrupted, or not cleanly)"
grep -q "interrupted" "$watch.stderr" || fail "no 'interrupted' line on stderr"
left=$(find "$watch" -name '*.part*')
[ -z "$left" ] || fail "temporary files left: $left"
n=0
while IFS= read -r png; do
  tail -c 12 "$png" | grep -q IEND || fail "$png is truncated (no IEND chunk at its end)"
  n=$((n + 1))
done < <(find "$watch" -name '*.png')
[ "$n" -ge 1 ] || fail "no complete PNG written before the interrupt"
for f in "${expect[@]}"; do [ -s "$f" ] || fail "expected file $f missing or empty"; done
echo "test_stop_signal: stopped with 130 after $n complete PNG files"
