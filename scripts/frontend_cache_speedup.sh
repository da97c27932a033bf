#!/bin/bash
# The front-end cache's speed-up on a back-end sweep: scenes/sweeps/slam_tuning.yaml
# (the default loop, 12 trials of slam.* options and noise seeds) run one
# trial at a time without the cache, then with a fresh cache (its first trial
# builds the entry, the other 11 hit it). Checks that every trial's metrics
# are identical both ways, then prints the median wall time per trial of the
# full runs and of the hits (each trial's own timing.wall_s plus its process
# start and outputs: log.txt's elapsed time) and their ratio.
#   scripts/frontend_cache_speedup.sh [SPEC]    (needs build/harness/salsa)
set -euo pipefail
cd "$(dirname "$0")/.."
readonly SALSA=$PWD/build/harness/salsa SPEC=${1:-scenes/sweeps/slam_tuning.yaml}
[[ -x $SALSA ]] || { echo "frontend_cache_speedup: $SALSA not built (make build)" >&2; exit 2; }
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
# Per trial: id, wall seconds of the whole `salsa run` (start to exit).
run_sweep() {  # DIR [sweep run options...]
  local dir=$1
  shift
  "$SALSA" sweep plan "$SPEC" --out "$dir" >/dev/null
  local n
  n=$(python3 -c "import json,sys; print(len(json.load(open(sys.argv[1]))['trials']))" "$dir/plan.json")
  for ((i = 0; i < n; ++i)); do
    local t0 t1
    t0=$(date +%s.%N)
    # exit 1 when the trial missed its thresholds: a result like any other here
    CI=1 "$SALSA" sweep run "$dir" --index "$i" "$@" >/dev/null || [[ $? == 1 ]]
    t1=$(date +%s.%N)
    echo "$i $(echo "$t1 - $t0" | bc)" >>"$dir/times.txt"
  done
}
run_sweep "$TMP/full"
run_sweep "$TMP/cached" --frontend-cache "$TMP/cache"
python3 - "$TMP" <<'PY'
import json, pathlib, statistics, sys
tmp = pathlib.Path(sys.argv[1])
def trials(name):
    plan = json.load(open(tmp / name / "plan.json"))
    times = dict(l.split() for l in open(tmp / name / "times.txt"))
    out = []
    for i, t in enumerate(plan["trials"]):
        rep = json.load(open(tmp / name / "trials" / t["id"] / "report.json"))
        out.append((t["id"], float(times[str(i)]), rep))
    return out
full, cached = trials("full"), trials("cached")
same = all(a[2]["metrics"] == b[2]["metrics"] for a, b in zip(full, cached))
status = [c[2]["provenance"].get("frontend_cache", {}).get("status") for c in cached]
hits = [c[1] for c, s in zip(cached, status) if s == "hit"]
built = [c[1] for c, s in zip(cached, status) if s == "built"]
full_t = [f[1] for f in full]
print(f"trials: {len(full)}; cache: {status.count('built')} built, {status.count('hit')} hit")
print(f"metrics identical with and without the cache: {same}")
print(f"per trial, median: full run {statistics.median(full_t):.2f} s, "
      f"building run {statistics.median(built):.2f} s, hit {statistics.median(hits):.2f} s")
print(f"speed-up of a hit over a full run: {statistics.median(full_t) / statistics.median(hits):.1f}x")
sys.exit(0 if same else 1)
PY
