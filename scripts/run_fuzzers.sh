#!/usr/bin/env bash
# Runs every libFuzzer target of a sanitize build for SECONDS each, on a copy of
# its committed seed corpus (tests/fuzz/corpus/<name>/); exits 1 on a crash,
# naming the target and the saved input.
# Usage: scripts/run_fuzzers.sh BUILD_DIR SECONDS
set -euo pipefail
build=${1:?usage: run_fuzzers.sh BUILD_DIR SECONDS}
seconds=${2:?usage: run_fuzzers.sh BUILD_DIR SECONDS}
root=$(cd "$(dirname "$0")/.." && pwd)
work="$build/fuzz"
mkdir -p "$work"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=0 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export LSAN_OPTIONS=suppressions=$root/tests/sanitize/lsan.supp:print_suppressions=0
status=0
for corpus in "$root"/tests/fuzz/corpus/*/; do
  name=$(basename "$corpus")
  bin="$build/tests/fuzz/fuzz_$name"
  [[ -x "$bin" ]] || { echo "fuzz: $bin is not built (make sanitize)" >&2; exit 1; }
  rm -rf "$work/$name" && mkdir -p "$work/$name" && cp "$corpus"/* "$work/$name"/
  echo "fuzz: $name for ${seconds}s on $(ls "$corpus" | wc -l) seed inputs"
  # The spec target resolves scenario paths against the working folder: run from the project root.
  if ! (cd "$root" && "$bin" -max_total_time="$seconds" -timeout=20 -rss_limit_mb=4096 -max_len=65536 \
        -artifact_prefix="$work/$name-" -print_final_stats=1 "$work/$name" > "$work/$name.log" 2>&1); then
    echo "fuzz: $name FOUND A CRASH; the input is $(ls "$work/$name"-crash-* "$work/$name"-timeout-* "$work/$name"-leak-* 2>/dev/null | head -1); log: $work/$name.log" >&2
    tail -40 "$work/$name.log" >&2
    status=1
  else
    grep -E "stat::number_of_executed_units|stat::new_units_added" "$work/$name.log" | tr '\n' ' '; echo
  fi
done
exit $status
