#!/usr/bin/env bash
# Checks that every C/C++ file in git is formatted with the house style (.clang-format, applied once to the tree):
# lists the files clang-format would change and exits 1 if there is one. Fix with `clang-format -i FILE...`.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
command -v clang-format >/dev/null || { echo "check_format: clang-format not found (scripts/install_deps.sh installs it)" >&2; exit 2; }
cd "$ROOT"
files() { git ls-files '*.cpp' '*.hpp' '*.h'; }
bad=()
# one clang-format run over all files; only when it objects, one run per file to name them
if ! files | xargs clang-format --dry-run -Werror >/dev/null 2>&1; then
  while IFS= read -r f; do
    clang-format --dry-run -Werror "$f" >/dev/null 2>&1 || bad+=("$f")
  done < <(files)
fi
if [[ ${#bad[@]} -gt 0 ]]; then
  echo "check_format: ${#bad[@]} file(s) not in the house style (clang-format -i them):" >&2
  printf '  %s\n' "${bad[@]}" >&2
  exit 1
fi
echo "check_format: $(files | wc -l) files in the house style ($(clang-format --version | head -1))"
