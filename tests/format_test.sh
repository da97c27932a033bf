#!/usr/bin/env bash
# Formatting: every C++ file git tracks is as clang-format (.clang-format)
# leaves it. Prints the files that are not and how to fix them. Exit 77 (skip)
# when clang-format is not installed (scripts/install_deps.sh installs it).
set -euo pipefail
root=${1:?usage: format_test.sh SOURCE_DIR}
cd "$root"
command -v clang-format >/dev/null || { echo "format: clang-format not installed: skipped"; exit 77; }
mapfile -t files < <(git ls-files -- '*.cc' '*.h' 2>/dev/null || find core sim harness tests -name '*.cc' -o -name '*.h')
[[ ${#files[@]} -gt 0 ]] || { echo "format: no C++ files found under $root" >&2; exit 1; }
pattern='s/^\([^:]*\):[0-9]*:[0-9]*: error: code should be clang-formatted.*/\1/p'
# The check reads clang-format's diagnostics: make sure it still recognises them.
probe=$(mktemp --suffix=.cc)
trap 'rm -f "$probe"' EXIT
printf 'int  badly_formatted ;\n' > "$probe"
if [[ -z $(clang-format --dry-run -Werror "$probe" 2>&1 | sed -n "$pattern") ]]; then
  echo "format: clang-format's diagnostics are not recognised: $(clang-format --version)" >&2
  exit 1
fi
# One clang-format process for every file; its diagnostics name each file that differs.
mapfile -t bad < <(printf '%s\0' "${files[@]}" | xargs -0 clang-format --dry-run -Werror 2>&1 |
                   sed -n "$pattern" | sort -u)
if [[ ${#bad[@]} -gt 0 ]]; then
  echo "format: ${#bad[@]} file(s) differ from .clang-format: ${bad[*]}" >&2
  echo "format: fix with: make format" >&2
  exit 1
fi
echo "format: ${#files[@]} files as .clang-format leaves them"
