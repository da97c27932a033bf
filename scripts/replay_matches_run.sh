#!/usr/bin/env bash
# For each scenario given: `salsa record`, `salsa run` and `salsa replay` of
# the recording, then report.json's numbers compared (everything but timing
# and provenance). Exits 1 when any replay differs from its run.
# Usage: scripts/replay_matches_run.sh [--set k=v ...] SCENARIO...
#   e.g. scripts/replay_matches_run.sh --set camera.width_px=320 --set camera.height_px=240 \
#          scenes/three_rooms/faults/*.yaml
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
salsa=${SALSA:-$root/build/harness/salsa}
sets=()
while [[ $# -gt 0 && $1 == --set ]]; do sets+=("$1" "$2"); shift 2; done
[[ $# -gt 0 ]] || { echo "usage: $0 [--set k=v ...] SCENARIO..." >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
status=0
for scenario in "$@"; do
  name=$(basename "$scenario" .yaml)
  "$salsa" record "$scenario" --out "$work/$name-rec" "${sets[@]}" > /dev/null
  run_rc=0; "$salsa" run "$scenario" --out "$work/$name-run" --outputs report "${sets[@]}" > /dev/null || run_rc=$?
  rep_rc=0; "$salsa" replay "$work/$name-rec" --out "$work/$name-rep" --outputs report > /dev/null || rep_rc=$?
  if python3 - "$work/$name-run/report.json" "$work/$name-rep/report.json" <<'PY'
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
for r in (a, b):
    r.pop("timing"); r.pop("provenance")
sys.exit(0 if a == b else 1)
PY
  then
    echo "$name: replay == run (exit $run_rc)"
  else
    echo "$name: REPLAY DIFFERS from run (exits $run_rc / $rep_rc)"; status=1
  fi
done
exit $status
