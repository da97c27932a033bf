#!/bin/bash
# Local sweep throughput: the same 8 trials (the living-room loop `quick` at
# 320x240, noise seeds 1-8) run one at a time on two threads (-j 1, the
# default), one at a time on one thread (-j 1 --trial-threads 1), and two at a
# time (-j 2), ROUNDS times each; prints every time and the medians' ratios.
#   scripts/sweep_throughput.sh [ROUNDS]    (default 3; needs build/harness/salsa)
set -euo pipefail
cd "$(dirname "$0")/.."
readonly SALSA=$PWD/build/harness/salsa ROUNDS=${1:-3}
[[ -x $SALSA ]] || { echo "sweep_throughput: $SALSA not built (make build)" >&2; exit 2; }
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
cat >"$TMP/spec.yaml" <<SPEC
scenarios: [$PWD/scenes/three_rooms/quick.yaml]
seeds: 1-8
set: {camera.width_px: 320, camera.height_px: 240}
SPEC
declare -A times
configs=("-j 1" "-j 1 --trial-threads 1" "-j 2")
for ((r = 1; r <= ROUNDS; ++r)); do
  for c in "${configs[@]}"; do
    rm -rf "$TMP/sweep"
    "$SALSA" sweep plan "$TMP/spec.yaml" --out "$TMP/sweep" >/dev/null
    t0=$(date +%s.%N)
    # shellcheck disable=SC2086  # the options are words
    CI=1 "$SALSA" sweep run "$TMP/sweep" $c >/dev/null
    t=$(echo "$(date +%s.%N) - $t0" | bc)
    printf 'round %d  %-24s %6.1f s\n' "$r" "$c" "$t"
    times[$c]+="$t "
  done
done
median() { tr ' ' '\n' <<<"$1" | grep . | sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2}'; }
m1=$(median "${times[-j 1]}"); m1t=$(median "${times[-j 1 --trial-threads 1]}"); m2=$(median "${times[-j 2]}")
printf 'median: -j 1 %.1f s, -j 1 --trial-threads 1 %.1f s, -j 2 %.1f s\n' "$m1" "$m1t" "$m2"
printf -- '-j 2 against -j 1: %.2fx; against the same one-thread trials one at a time: %.2fx\n' \
  "$(echo "$m1 / $m2" | bc -l)" "$(echo "$m1t / $m2" | bc -l)"
