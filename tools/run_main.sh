#!/usr/bin/env bash
# `make run`: the main job, a compact Monte Carlo campaign: the spin-stabilized NS at the largest separation error
# (3 sigma 3 deg/s transverse, 0.6 deg/s longitudinal), GPS+GLONASS, 200 trials, both estimators (the paper's
# visibility cone, and the time-domain SIL with the fsw in the loop on the in-process bus); prints the limited/full
# x hot/warm/cold probabilities with 95 % Wilson intervals and where the outputs went. A second run resumes the
# finished trials; after a code change (the folder then holds another code version's campaign, which the campaign
# refuses to mix) the old folder is kept as make-run.previous and the run starts afresh. `make run-sil` runs one
# trial through the three-process SIL instead.
set -euo pipefail
build=${1:?build dir}; shift
here=$(cd "$(dirname "$0")/.." && pwd)
jobs=$(nproc 2>/dev/null || echo 2)
out="$build/campaign/make-run"
err=$(mktemp)
trap 'rm -f "$err"' EXIT
run() {
  "$build/bin/sepnav" campaign --scenario "$here/sim/scenarios/campaign/make_run_default.toml" --trials 200 \
    --jobs "$jobs" --seed 1 --out "$out" "$@" 2> >(tee "$err" >&2)
}
status=0
run "$@" || status=$?
if [ "$status" -ne 0 ] && grep -q "the folder holds another campaign" "$err"; then
  rm -rf "$out.previous"
  mv "$out" "$out.previous"
  echo "make run: $out held another code version's campaign: kept as $out.previous, starting afresh" >&2
  status=0
  run "$@" || status=$?
fi
exit "$status"
