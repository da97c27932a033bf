#!/usr/bin/env bash
# The layers may include only what is below them (docs/DESIGN.md, layout):
#   core/          core/ only (pure: no simulator, no files, no YAML)
#   assets/recipe/ assets/recipe/ only (the deterministic texture recipe)
#   sim/           sim/, core/geometry/, core/options_message.h and assets/recipe/
#   harness/       anything of ours but tests/
# Every `#include "..."` of ours in a layer's .h and .cc files is checked; a
# violation prints file:line and the include, and the script exits 1.
# Usage: tests/layering_test.sh [SOURCE_ROOT]   (default: the checkout)
set -euo pipefail
root=${1:-$(cd "$(dirname "$0")/.." && pwd)}
status=0
check() {  # LAYER ALLOWED_REGEX
  local layer=$1 allowed=$2
  [[ -d "$root/$layer" ]] || return 0
  while IFS= read -r hit; do
    local file=${hit%%:*} rest=${hit#*:}
    local line=${rest%%:*} inc=${rest#*\"}
    inc=${inc%\"}
    # Only our own top-level folders are layers; system and third-party includes use <...>.
    [[ "$inc" =~ ^(core|sim|harness|assets|tests)/ ]] || continue
    if ! [[ "$inc" =~ $allowed ]]; then
      echo "layering: ${file#$root/}:$line includes \"$inc\", which $layer/ may not" >&2
      status=1
    fi
  done < <(grep -rnoE --include='*.h' --include='*.cc' '^\s*#\s*include\s+"[^"]+"' "$root/$layer" || true)
}
check core '^core/'
check assets/recipe '^assets/recipe/'
check sim '^(sim/|core/geometry/|core/options_message\.h$|assets/recipe/)'
check harness '^(core|sim|harness|assets)/'
if [[ $status -eq 0 ]]; then echo "layering: every include of core/, sim/, assets/recipe/ and harness/ is allowed"; fi
exit $status
