# Sourced by run_sanitizers.sh and run_fuzz.sh: the one clang + AddressSanitizer + UndefinedBehaviorSanitizer build
# (-fno-sanitize-recover) both stages use, so it is configured identically and built once. Sets SAN_BUILD_DIR.
#   SAN_BUILD_DIR (default build-san/; FUZZ_BUILD_DIR is accepted as the old name)
ROOT="${ROOT:-$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)}"
SAN_BUILD_DIR="${SAN_BUILD_DIR:-${FUZZ_BUILD_DIR:-$ROOT/build-san}}"
export CCACHE_DIR="${CCACHE_DIR:-$HOME/.ccache}"
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$ROOT}"
# Leaks are findings too; UBSan reports stop the program (-fno-sanitize-recover) with a stack.
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:symbolize=1}"
# Debug info (-g) makes ccache hash the build folder; CI clones into a new folder each time, so do not.
export CCACHE_NOHASHDIR="${CCACHE_NOHASHDIR:-1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"

configure_sanitizer_build() {
  mkdir -p "$SAN_BUILD_DIR"
  cmake -S "$ROOT" -B "$SAN_BUILD_DIR" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
        -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
        -DBUILD_FUZZERS=ON -DRV_SANITIZE=address,undefined \
        -DBUILD_TESTS=ON -DBUILD_PERF_TESTS=OFF -DBUILD_BENCH=OFF -DBUILD_SAMPLES=OFF -DBUILD_PYTHON=OFF \
        >"$SAN_BUILD_DIR/configure.log" 2>&1 ||
    { tail -20 "$SAN_BUILD_DIR/configure.log" >&2; echo "sanitizer build: configure failed" >&2; return 1; }
}
