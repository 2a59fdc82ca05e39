#!/usr/bin/env bash
# Builds and tests our modules inside OpenCV's own source tree (issue #15), the way OpenCV contrib users do:
#   1. Debian's OpenCV source (contrib included): a deb-src entry copied from this machine's deb entry,
#      `apt-get source opencv` once into $OPENCV_TREE_CACHE (reused afterwards);
#   2. configure OpenCV with OPENCV_EXTRA_MODULES_PATH = every module of ours whose CMakeLists.txt has an
#      ocv_define_module branch, BUILD_LIST = ts, python3 and ours (OpenCV adds their dependencies);
#   3. build with ccache, run opencv_test_<m> and a short opencv_perf_<m> against OpenCV's real opencv_ts,
#      and the pytest suite of python/test/test_<m>.py against the built cv2 (the same suite the standalone
#      robovision package runs in CTest).
# Exits non-zero if any step or test fails; prints the time of each phase.
# With --ts-syntax BUILD_DIR only step 1 runs, then every test and perf source of our modules is compiled
# (syntax only) against the real opencv_ts headers with BUILD_DIR's compile commands
# (scripts/real_ts_syntax_check.py): a minute or two instead of the hour a cold OpenCV build takes, so CI runs it.
#   OPENCV_TREE_CACHE (default ~/.cache/robovision/opencv-src)
#   OPENCV_TREE_BUILD (default ~/.cache/robovision/opencv-tree-build: outside the checkout, see below)
#   JOBS (default nproc)   OPENCV_TREE_MODULES (default: all of ours, e.g. "epf sec"; the modules of ours they
#   depend on are built too. Another module list gives another opencv2/opencv_modules.hpp, which core/base.hpp
#   includes, so it misses ccache for every OpenCV source: a cold build again)
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
CACHE="${OPENCV_TREE_CACHE:-$HOME/.cache/robovision/opencv-src}"
# Every path of the build must be the same from one checkout to the next, or ccache misses all of it (a build
# folder inside a fresh clone at a new path compiled all 662 sources again): so the build folder has a fixed
# default outside the checkout, and OpenCV reaches our modules through a link next to it that is pointed at
# this checkout on every run (the whole checkout, so "<module>/../../cmake" still resolves inside it).
BUILD="${OPENCV_TREE_BUILD:-$HOME/.cache/robovision/opencv-tree-build}"
CHECKOUT_LINK="$BUILD.checkout"
JOBS="${JOBS:-$(nproc)}"
PY=/usr/bin/python3   # Debian's python: NumPy and pytest are there, a pyenv python on PATH has neither
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
export CCACHE_DIR="${CCACHE_DIR:-$HOME/.ccache}"

say() { echo "check_opencv_tree: $*"; }
fail() { echo "check_opencv_tree: $*" >&2; exit 1; }
timed() {  # timed <phase> <command...>: runs the command, prints how long it took, returns its status
  local phase=$1 start=$SECONDS rc=0; shift
  "$@" || rc=$?
  say "$phase took $((SECONDS - start)) s"
  return $rc
}

# --- 1. OpenCV's source from Debian -------------------------------------------------------------------------
DEB_SRC_LIST=/etc/apt/sources.list.d/robovision-opencv-src.sources

# Prints the URI and components of the machine's deb entry for the release suite (deb822 or one-line format).
main_archive_entry() {
  local suite=$1
  "$PY" - "$suite" <<'PY'
import glob, sys
suite = sys.argv[1]
def stanzas():
    for path in sorted(glob.glob('/etc/apt/sources.list.d/*.sources')) + ['/etc/apt/sources.list']:
        try:
            text = open(path).read()
        except OSError:
            continue
        if path.endswith('.sources'):
            for block in text.split('\n\n'):
                fields = {}
                for line in block.splitlines():
                    if ':' in line and not line.lstrip().startswith('#'):
                        key, value = line.split(':', 1)
                        fields[key.strip()] = value.strip()
                yield fields.get('Types', '').split(), fields.get('URIs', '').split(), \
                      fields.get('Suites', '').split(), fields.get('Components', '').split(), fields.get('Signed-By', '')
        else:
            for line in text.splitlines():
                words = line.split('#', 1)[0].split()
                if words and words[1:2] and words[1].startswith('['):
                    words = [words[0]] + [w for w in words[1:] if not (w.startswith('[') or w.endswith(']') or '=' in w)]
                if len(words) >= 4:
                    yield [words[0]], [words[1]], [words[2]], words[3:], ''
for types, uris, suites, components, signed in stanzas():
    if 'deb' in types and suite in suites and uris:
        print(uris[0], ' '.join(components), signed)
        sys.exit(0)
sys.exit(1)
PY
}

add_deb_src_entry() {
  [ -f "$DEB_SRC_LIST" ] && return 0
  local suite uri components signed
  suite="$(. /etc/os-release && echo "$VERSION_CODENAME")"
  read -r uri components signed < <(main_archive_entry "$suite") \
      || fail "no 'deb' entry for suite $suite in /etc/apt/sources.list{,.d/}: cannot add deb-src"
  say "adding deb-src $uri $suite $components to $DEB_SRC_LIST"
  {
    echo "# Added by robovision scripts/check_opencv_tree.sh: Debian's OpenCV source for the in-tree build."
    echo "Types: deb-src"
    echo "URIs: $uri"
    echo "Suites: $suite"
    echo "Components: $components"
    [ -n "$signed" ] && echo "Signed-By: $signed"
  } | $SUDO tee "$DEB_SRC_LIST" >/dev/null
  $SUDO apt-get -o DPkg::Lock::Timeout=900 update -qq
}

opencv_source_dir() { ls -d "$CACHE"/opencv-4*/ 2>/dev/null | head -n 1; }

fetch_opencv_source() {
  [ -n "$(opencv_source_dir)" ] && [ -f "$(opencv_source_dir)/CMakeLists.txt" ] && return 0
  add_deb_src_entry
  if ! dpkg-query -W -f='${Status}' dpkg-dev 2>/dev/null | grep -q "install ok installed"; then
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get -o DPkg::Lock::Timeout=900 install -y -qq dpkg-dev >/dev/null
  fi
  mkdir -p "$CACHE"
  (cd "$CACHE" && apt-get source -qq opencv >apt-source.log 2>&1) || { cat "$CACHE/apt-source.log" >&2; fail "apt-get source opencv failed"; }
}

# --- 2. configure ---------------------------------------------------------------------------------------------
# Our modules: every folder under modules/ whose CMakeLists.txt has an ocv_define_module branch.
our_modules() {
  if [ -n "${OPENCV_TREE_MODULES:-}" ]; then echo "$OPENCV_TREE_MODULES"; return; fi
  local d
  for d in "$ROOT"/modules/*/; do
    if grep -Eq 'ocv_(define|add)_module *\(' "$d/CMakeLists.txt" 2>/dev/null; then basename "$d"; fi
  done | tr '\n' ' '
}

# The opencv_<x> modules a module's in-tree branch names: its ocv_define_module / ocv_add_module call and the
# DEPENDS_ON lists of its tests (the block from `if(COMMAND ocv_define_module)` to its first return/else/endif).
declared_deps() {
  awk '/if *\( *COMMAND +ocv_define_module *\)/ && !on { on = 1; depth = 0; next }
       !on { next }
       /^[[:space:]]*if *\(/ { depth++ }
       /^[[:space:]]*endif *\(/ { if (depth-- == 0) exit }
       depth == 0 && /^[[:space:]]*(return|else) *\(/ { exit }
       { print }' \
      "$ROOT/modules/$1/CMakeLists.txt" | sed 's/#.*//' | { grep -o 'opencv_[a-z0-9_]*' || true; } \
      | grep -v -e '^opencv_test_' -e '^opencv_perf_' -e "^opencv_$1\$" | sed 's/^opencv_//' | sort -u
}

configure_opencv() {
  local src=$1 mods=$2 m d extra="" list="ts,python3,python_bindings_generator" visited=" " i=0
  # Our modules to build: the requested ones and, transitively, the modules of ours they depend on (e.g.
  # OPENCV_TREE_MODULES=omnivio needs omnidata, omnisim, omnicam, omnieval in the path too, not only listed).
  local -a queue
  read -r -a queue <<<"$mods"
  while [ "$i" -lt "${#queue[@]}" ]; do
    m=${queue[$i]}
    i=$((i + 1))
    case "$visited" in *" $m "*) continue ;; esac
    visited="$visited$m "
    extra="$extra;$CHECKOUT_LINK/modules/$m"
    case ",$list," in *",$m,"*) ;; *) list="$list,$m" ;; esac
    for d in $(declared_deps "$m"); do
      if [ -f "$ROOT/modules/$d/CMakeLists.txt" ]; then queue+=("$d"); continue; fi
      case ",$list," in *",$d,"*) continue ;; esac
      list="$list,$d"
      # a contrib dependency (ximgproc, ccalib, ...) is added as an extra module folder of its own
      [ -d "$src/contrib/modules/$d" ] && extra="$extra;$src/contrib/modules/$d"
    done
  done
  extra="${extra#;}"
  local tests="${mods// /,}"
  say "BUILD_LIST=$list"
  say "OPENCV_EXTRA_MODULES_PATH=$extra"
  # Flags: the Debian source has no 3rdparty/ bundles (DESIGN.md field note); nothing may download
  # (IPP, ADE); GUI/video back ends and OpenCL are off because no test of ours uses them; CPU_DISPATCH is
  # empty (each dispatched SSE4/AVX/AVX2/AVX-512 copy of a core/imgproc kernel is one more file to compile,
  # and none of our modules uses OpenCV's dispatcher); tests only for our modules.
  mkdir -p "$BUILD"
  ln -sfn "$ROOT" "$CHECKOUT_LINK"
  cmake -S "$src" -B "$BUILD" -G "Unix Makefiles" \
      -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache \
      -DOPENCV_EXTRA_MODULES_PATH="$extra" -DBUILD_LIST="$list" \
      -DOPENCV_BUILD_TEST_MODULES_LIST="$tests" -DOPENCV_BUILD_PERF_TEST_MODULES_LIST="$tests" \
      -DBUILD_TESTS=ON -DBUILD_PERF_TESTS=ON -DBUILD_EXAMPLES=OFF -DBUILD_opencv_apps=OFF \
      -DBUILD_DOCS=OFF -DBUILD_JAVA=OFF -DBUILD_opencv_python2=OFF \
      -DPYTHON3_EXECUTABLE="$PY" -DPYTHON_DEFAULT_EXECUTABLE="$PY" \
      -DWITH_OPENJPEG=OFF -DWITH_JASPER=OFF -DWITH_PROTOBUF=OFF -DBUILD_PROTOBUF=OFF -DWITH_QUIRC=OFF \
      -DWITH_ITT=OFF -DWITH_OPENEXR=OFF -DWITH_ADE=OFF -DBUILD_ZLIB=OFF -DBUILD_TIFF=OFF -DBUILD_JPEG=OFF \
      -DBUILD_PNG=OFF -DBUILD_WEBP=OFF -DWITH_IPP=OFF -DOPENCV_DOWNLOAD_TRIES_LIST= \
      -DWITH_GTK=OFF -DWITH_QT=OFF -DWITH_FFMPEG=OFF -DWITH_GSTREAMER=OFF -DWITH_V4L=OFF -DWITH_1394=OFF \
      -DWITH_OPENCL=OFF -DWITH_VTK=OFF -DWITH_CUDA=OFF -DCPU_DISPATCH= \
      >"$BUILD/rv_configure.log" 2>&1 || { tail -n 40 "$BUILD/rv_configure.log" >&2; fail "configure failed (log: $BUILD/rv_configure.log)"; }
  grep -E "C\+\+ standard|To be built|Python 3:|Interpreter|numpy" "$BUILD/rv_configure.log" | sed 's/^/  /'
  for m in $mods; do
    grep "To be built:" "$BUILD/rv_configure.log" | grep -qw "$m" || fail "OpenCV does not build module $m (see $BUILD/rv_configure.log)"
  done
}

# --- 3. build and test ----------------------------------------------------------------------------------------
build_opencv() {
  local mods=$1 targets="opencv_python3" m t known
  known="$(cmake --build "$BUILD" --target help 2>/dev/null)"
  for m in $mods; do
    targets="$targets opencv_$m"
    # not every module has perf tests (omnidata, omnieval, omnisim: accuracy tests only)
    for t in opencv_test_$m opencv_perf_$m; do
      if grep -qw -- "$t" <<<"$known"; then targets="$targets $t"; fi
    done
  done
  # shellcheck disable=SC2086
  nice -n 10 cmake --build "$BUILD" -j "$JOBS" --target $targets >"$BUILD/rv_build.log" 2>&1 \
      || { grep -E "error|Error" "$BUILD/rv_build.log" | head -n 40 >&2; fail "build failed (log: $BUILD/rv_build.log)"; }
}

run_tests() {
  local mods=$1 m bin="$BUILD/bin" status=0 pytests=()
  export OPENCV_TEST_DATA_PATH="$ROOT/data"
  for m in $mods; do
    say "opencv_test_$m"
    "$bin/opencv_test_$m" >"$BUILD/rv_test_$m.log" 2>&1 || { grep -E "FAILED|Failure|error" "$BUILD/rv_test_$m.log" | head -n 30 >&2; status=1; }
    grep -E "^\[  (PASSED|FAILED|SKIPPED) |tests ran" "$BUILD/rv_test_$m.log" | sed 's/^/  /'
    [ -f "$ROOT/python/test/test_$m.py" ] && pytests+=("$ROOT/python/test/test_$m.py")
    [ -x "$bin/opencv_perf_$m" ] || { say "$m has no perf tests"; continue; }
    # short perf run: OpenCV's sanity mode, as its own CTest entry opencv_sanity_<m> runs it
    say "opencv_perf_$m (--perf_min_samples=1 --perf_force_samples=1 --perf_verify_sanity)"
    "$bin/opencv_perf_$m" --perf_min_samples=1 --perf_force_samples=1 --perf_verify_sanity \
        >"$BUILD/rv_perf_$m.log" 2>&1 || { grep -E "FAILED|Failure|error" "$BUILD/rv_perf_$m.log" | head -n 30 >&2; status=1; }
    grep -E "^\[  (PASSED|FAILED|SKIPPED) |tests ran" "$BUILD/rv_perf_$m.log" | sed 's/^/  /'
  done
  # the same pytest suite as the standalone package's, against OpenCV's own cv2 bindings
  if [ ${#pytests[@]} -gt 0 ]; then
    say "pytest (cv2 bindings) ${pytests[*]}"
    ROBOVISION_PY_BACKEND=cv2 PYTHONPATH="$BUILD/python_loader${PYTHONPATH:+:$PYTHONPATH}" \
        "$PY" -m pytest -q -p no:cacheprovider "${pytests[@]}" || status=1
  fi
  return $status
}

ts_syntax_main() {
  local build=${1:-}
  [ -n "$build" ] && [ -f "$build/compile_commands.json" ] \
      || { echo "check_opencv_tree: --ts-syntax needs a build folder with compile_commands.json" >&2; exit 2; }
  timed "fetching OpenCV's source (deb-src, apt-get source)" fetch_opencv_source
  timed "syntax check against the real opencv_ts" "$PY" "$ROOT/scripts/real_ts_syntax_check.py" "$build" \
      "$(opencv_source_dir)" "$JOBS" || fail "a test does not compile against OpenCV's real opencv_ts"
}

main() {
  local mods src
  if [ "${1:-}" = "--ts-syntax" ]; then ts_syntax_main "${2:-}"; return; fi
  mods="$(our_modules)"
  [ -n "$mods" ] || fail "no module under $ROOT/modules has an ocv_define_module branch"
  say "modules: $mods"
  timed "fetching OpenCV's source (deb-src, apt-get source)" fetch_opencv_source
  src="$(opencv_source_dir)"
  say "OpenCV source: $src"
  timed "configure" configure_opencv "${src%/}" "$mods"
  timed "build" build_opencv "$mods"
  timed "tests" run_tests "$mods" || fail "tests failed"
  say "all passed"
}

# Sourcing the script (tests of its helpers) defines the functions only.
if [ "${BASH_SOURCE[0]}" = "$0" ]; then main "$@"; fi
