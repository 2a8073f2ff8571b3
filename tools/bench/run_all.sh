#!/usr/bin/env bash
# `make bench`: run every benchmark of the project and print its results. Benchmarks measure speed and size;
# results go into docs/performance.md by hand, with the machine and the date. Each bench script is
# tools/bench/<area>_bench.sh taking the build dir; the list below is explicit so order is stable.
set -u
build=${1:?build dir}
echo "# SepNav benchmarks on $(uname -m), $(nproc) cores, $(date -u +%Y-%m-%dT%H:%MZ)"
rc=0
# The reproduction's quick plan here (the full plan takes minutes: tools/bench/reproduce_bench.sh BUILD by hand).
export REPRODUCE_BENCH_PLAN=${REPRODUCE_BENCH_PLAN:-quick}
for b in fsw fsw_epoch sim gnss sil campaign hil replay pil reproduce; do
  s="$(dirname "$0")/${b}_bench.sh"
  [ -x "$s" ] || continue
  echo "## $b"
  "$s" "$build" || { echo "bench $b FAILED"; rc=1; }
done
exit $rc
