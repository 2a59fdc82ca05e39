# Sourced by the omnivio bench scripts (omnivo_round2_bench.sh, omnivo_time_offset_bench.sh,
# omnivo_vi_init_bench.sh): the checks they share. Set BENCH_NAME before sourcing.
# Exit code 2 with one line on stderr for bad arguments or a missing tool, as every program of the project.

die() {
  echo "$BENCH_NAME: $*" >&2
  exit 2
}

# check_seeds LIST...: every seed a non-negative integer.
check_seeds() {
  local s
  for s in "$@"; do [[ $s =~ ^[0-9]+$ ]] || die "--seeds must hold numbers, got '$s'"; done
}

# tool BUILD_DIR NAME: the path of the executable NAME below BUILD_DIR.
tool() {
  local t
  [[ -d $1 ]] || die "build folder '$1' not found"
  t=$(find "$1" -type f -name "$2" -perm -u+x | head -1)
  [[ -n $t ]] || die "no $2 below $1"
  echo "$t"
}
