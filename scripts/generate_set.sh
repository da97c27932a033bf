#!/usr/bin/env bash
# Regenerates a named set of apartments: generate_set.sh SET [OUT_DIR] [FIRST-LAST]
#   SET train: seeds 0-999 (tune on these)   SET test: seeds 1000-1049 (report on these)
# Writes OUT_DIR/<seed>/ (default runs/apartments/SET/<seed>/) with `salsa generate`;
# an apartment already there is replaced whole. SALSA overrides the executable.
set -euo pipefail
set_name=${1:-}
case "$set_name" in
  train) first=0; last=999 ;;
  test) first=1000; last=1049 ;;
  *) echo "usage: $0 train|test [OUT_DIR] [FIRST-LAST]" >&2; exit 2 ;;
esac
out=${2:-runs/apartments/$set_name}
if [[ -n "${3:-}" ]]; then
  if [[ ! "$3" =~ ^([0-9]+)-([0-9]+)$ ]]; then echo "$0: seeds '$3': expected FIRST-LAST" >&2; exit 2; fi
  a=${BASH_REMATCH[1]}; b=${BASH_REMATCH[2]}
  if (( a < first || b > last || a > b )); then
    echo "$0: seeds $3 are not all in the $set_name set ($first-$last)" >&2; exit 2
  fi
  first=$a; last=$b
fi
salsa=${SALSA:-build/harness/salsa}
n=$(( last - first + 1 ))
i=0
for seed in $(seq "$first" "$last"); do
  i=$(( i + 1 ))
  printf '[%d/%d] ' "$i" "$n"
  "$salsa" generate --seed "$seed" --out "$out/$seed"
done
