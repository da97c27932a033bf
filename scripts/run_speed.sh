#!/bin/bash
# The speed of one run: a scenario (default: the default loop) run ROUNDS times
# on one thread and on two (interleaved, so both see the same machine), with
# each run's real-time factor and the stage breakdown per camera frame from
# report.json's `timing`; prints the medians and their ratio. The numbers of
# every run must be the same (report.json but `timing`): checked here too.
#   scripts/run_speed.sh [ROUNDS] [SCENARIO] [--set ...]   (default 3; needs build/harness/salsa)
set -euo pipefail
cd "$(dirname "$0")/.."
readonly SALSA=$PWD/build/harness/salsa ROUNDS=${1:-3} SCENARIO=${2:-scenes/three_rooms/loop.yaml}
shift $(($# < 2 ? $# : 2))
[[ -x $SALSA ]] || { echo "run_speed: $SALSA not built (make build)" >&2; exit 2; }
[[ -f $SCENARIO ]] || { echo "run_speed: $SCENARIO: no such scenario" >&2; exit 2; }
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
for ((r = 1; r <= ROUNDS; ++r)); do
  for threads in 1 2; do
    rc=0
    CI=1 "$SALSA" run "$SCENARIO" --threads "$threads" --outputs report --out "$TMP/r$r-t$threads" \
      "$@" >/dev/null 2>"$TMP/err" || rc=$?
    ((rc <= 1)) || { cat "$TMP/err" >&2; echo "run_speed: salsa run exited $rc" >&2; exit 1; }
  done
done
python3 - "$TMP" "$ROUNDS" <<'PY'
import json, statistics, sys
tmp, rounds = sys.argv[1], int(sys.argv[2])
rtf, first = {1: [], 2: []}, None
for r in range(1, rounds + 1):
    for t in (1, 2):
        j = json.load(open(f"{tmp}/r{r}-t{t}/report.json"))
        tm = j.pop("timing")
        j.get("provenance", {}).pop("build", None)
        if first is None:
            first = j
        elif j["metrics"] != first["metrics"]:
            sys.exit(f"run_speed: round {r} on {t} thread(s) gave other metrics")
        frames = tm.get("camera_frames") or 1
        stages = "  ".join(f"{k} {v / frames:5.1f}" for k, v in sorted(tm["stage_ms"].items()))
        print(f"round {r}  threads {t}  wall {tm['wall_s']:6.2f} s  rtf {tm['real_time_factor']:5.2f}"
              f"  ms/frame: {stages}")
        rtf[t].append(tm["real_time_factor"])
m1, m2 = statistics.median(rtf[1]), statistics.median(rtf[2])
print(f"median rtf: 1 thread {m1:.2f}, 2 threads {m2:.2f} ({m2 / m1:.2f}x); the same metrics in every run")
PY
