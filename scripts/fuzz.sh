#!/usr/bin/env bash
# Build the deck-reader fuzzer (clang, libFuzzer, ASan + UBSan) and run it.
#   scripts/fuzz.sh [seconds=600] [build-dir=build-fuzz]
# The seed corpus is every file under tests/data/decks (good and broken decks); new interesting
# inputs go to <build-dir>/corpus, crashes/timeouts/leaks to <build-dir>/findings. Exit status is 0
# when the run found nothing, 1 when it left findings.
set -euo pipefail
seconds="${1:-600}"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${2:-$root/build-fuzz}"
jobs="${FUZZ_BUILD_JOBS:-2}"

cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DDEMCAL_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++ >/dev/null
cmake --build "$build" --target fuzz_deck_reader -j "$jobs"

corpus="$build/corpus"
findings="$build/findings"
mkdir -p "$corpus" "$findings"
seeds="$root/tests/data/decks"

log="$build/fuzz.log"
set +e
# -timeout: an input that takes a second is a hang for a reader of small files.
# -rss_limit_mb: memory stays bounded; ASan's own overhead is included.
"$build/tests/fuzz/fuzz_deck_reader" "$corpus" "$seeds" \
  -max_total_time="$seconds" -max_len=16384 -timeout=2 -rss_limit_mb=2048 \
  -artifact_prefix="$findings/" -print_final_stats=1 2>&1 | tee "$log" | grep -E "^#[0-9]+.*(pulse|DONE)|ERROR|SUMMARY|stat::"
status=${PIPESTATUS[0]}
set -e

execs="$(grep -Eo 'stat::number_of_executed_units: *[0-9]+' "$log" | grep -Eo '[0-9]+$' || true)"
found="$(find "$findings" -type f | wc -l)"
echo "fuzz: ${seconds} s, ${execs:-?} executions, ${found} finding(s) in $findings, exit ${status}"
[ "$found" -eq 0 ] && [ "$status" -eq 0 ]
