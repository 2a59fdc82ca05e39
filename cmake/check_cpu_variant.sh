#!/bin/sh
# Checks the instruction-set isolation of a library built with rv_add_cpu_variant (cmake/RvModule.cmake):
# AVX instructions (VEX-encoded: every mnemonic starting with v, or a %ymm register) may appear only in
# functions of the avx2 namespace or in functions local to the AVX2 object (compiler clones, anonymous
# namespaces), which only AVX2 code calls. Anything else would be a baseline entry point that runs AVX2
# code, i.e. an illegal instruction on a CPU without AVX2 (the linker merged the wrong copy of an inline
# function). Usage: check_cpu_variant.sh LIBRARY
lib=$1
if [ ! -f "$lib" ]; then echo "check_cpu_variant: no library '$lib'" >&2; exit 2; fi
for tool in nm objdump; do
  command -v $tool >/dev/null || { echo "check_cpu_variant: $tool not found (binutils)" >&2; exit 2; }
done
locals=$(mktemp) || exit 2
trap 'rm -f "$locals"' EXIT
# addresses of the local (lower-case type) text symbols
nm --defined-only "$lib" | awk '$2 == "t" { print $1 }' > "$locals"
objdump -d -C --no-show-raw-insn "$lib" | awk -v localsFile="$locals" '
BEGIN { while ((getline a < localsFile) > 0) isLocal[a] = 1; avx = 0; bad = 0 }
/^[0-9a-f]+ <.*>:$/ {
  addr = $1; fn = $0; sub(/^[0-9a-f]+ </, "", fn); sub(/>:$/, "", fn); next
}
/^ +[0-9a-f]+:\t/ {
  split($0, part, "\t"); m = part[2]; sub(/ .*/, "", m)
  if (m ~ /^v/ || part[2] ~ /%ymm/) {
    ++avx
    if (fn !~ /::avx2::/ && !(addr in isLocal) && !(fn in reported)) {
      reported[fn] = 1; ++bad
      print "AVX instruction " m " in shared function " fn > "/dev/stderr"
    }
  }
}
END {
  if (avx == 0) { print "check_cpu_variant: no AVX code at all: the AVX2 build is missing" > "/dev/stderr"; exit 1 }
  if (bad > 0) exit 1
  print "check_cpu_variant: " avx " AVX instructions, all inside the avx2 build"
}'
