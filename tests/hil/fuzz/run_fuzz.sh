#!/usr/bin/env bash
# Runs the libFuzzer targets of a `make fuzz-build` tree side by side for a bounded time each, seeded from the
# corpus in the repository (read only): new inputs go to FUZZ_BUILD/out/corpus/T, crash reproducers to
# FUZZ_BUILD/out/artifacts/T. Fails when a target crashes, trips a sanitizer or does not finish.
#   tests/hil/fuzz/run_fuzz.sh FUZZ_BUILD SECONDS          (FUZZ_SEED=N for another seed; 1 by default)
set -uo pipefail
fb=$(cd "$1" && pwd); secs=$2; seed=${FUZZ_SEED:-1}
src=$(cd "$(dirname "$0")" && pwd)
out=$fb/out
# UBX: a frame with the largest payload the length field allows (8 + 65535 bytes). NMEA: streams of sentences
# (82 characters each at most), 4 KiB covers about fifty.
declare -A max_len=([ubx]=65543 [nmea]=4096)
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0} UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1}
pids=()
for t in ubx nmea; do
  mkdir -p "$out/corpus/$t" "$out/artifacts/$t"
  "$fb/bin/fuzz_$t" -max_total_time="$secs" -max_len="${max_len[$t]}" -timeout=20 -rss_limit_mb=2048 -seed="$seed" \
    -print_final_stats=1 -artifact_prefix="$out/artifacts/$t/" "$out/corpus/$t" "$src/corpus/$t" \
    >"$out/fuzz_$t.log" 2>&1 &
  pids+=($!)
done
rc=0; i=0
for t in ubx nmea; do
  if wait "${pids[$i]}"; then
    runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$out/fuzz_$t.log")
    eps=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$out/fuzz_$t.log")
    cov=$(grep -o 'cov: [0-9]*' "$out/fuzz_$t.log" | tail -1)
    echo "fuzz_$t: ${secs} s, ${runs:-?} runs (${eps:-?}/s), ${cov:-cov: ?}, corpus $(ls "$src/corpus/$t" | wc -l) seeds + $(ls "$out/corpus/$t" | wc -l) new (in $out/corpus/$t), no crash"
  else
    rc=1
    echo "fuzz_$t: FAILED (log $out/fuzz_$t.log; reproducers in $out/artifacts/$t)"
    tail -40 "$out/fuzz_$t.log"
  fi
  i=$((i + 1))
done
exit $rc
