#!/usr/bin/env bash
# The layering check must fail on a wrong include: a tree where core/ includes
# sim/, sim/ includes harness/ or core/ beyond core/geometry/ and
# core/options_message.h gives exit 1 naming each; the same tree with
# allowed includes only gives 0.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$tmp/core/slam" "$tmp/sim" "$tmp/harness"
printf '#include <vector>\n#include "core/geometry/pose2.h"\n' > "$tmp/core/slam/ok.h"
printf '#include "core/geometry/angles.h"\n#include "core/options_message.h"\n#include "sim/world.h"\n' > "$tmp/sim/ok.cc"
printf '#include "sim/world.h"\n#include "core/slam/ok.h"\n' > "$tmp/harness/ok.cc"
"$here/layering_test.sh" "$tmp" || { echo "layering_negative: an allowed tree was refused" >&2; exit 1; }
printf '#include "sim/world.h"\n' > "$tmp/core/slam/bad.h"
printf '  #include "harness/errors.h"\n' > "$tmp/sim/bad.cc"
printf '#include "core/options_message.hpp"\n#include "core/slam/ekf_slam.h"\n' > "$tmp/sim/bad_core.cc"
if out=$("$here/layering_test.sh" "$tmp" 2>&1); then
  echo "layering_negative: core/ including sim/ was not caught" >&2
  exit 1
fi
grep -q 'core/slam/bad.h:1 includes "sim/world.h"' <<<"$out" || { echo "$out" >&2; exit 1; }
grep -q 'sim/bad.cc:1 includes "harness/errors.h"' <<<"$out" || { echo "$out" >&2; exit 1; }
grep -q 'sim/bad_core.cc:1 includes "core/options_message.hpp"' <<<"$out" || { echo "$out" >&2; exit 1; }
grep -q 'sim/bad_core.cc:2 includes "core/slam/ekf_slam.h"' <<<"$out" || { echo "$out" >&2; exit 1; }
echo "layering_negative: every wrong include was caught"
