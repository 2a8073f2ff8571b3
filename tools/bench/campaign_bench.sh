#!/usr/bin/env bash
# Campaign budget (issue 6): the cone estimator, 10^4 trials on 2 jobs (budget 30 s), its growth with trials and
# with the visibility sampling step; the SIL estimator's trials per second at 1 Hz and 2 Hz (budget: 10^4
# one-orbit trials at 1 Hz within 10 minutes on 2 cores). Argument: the build dir. Outputs go to a temporary
# folder that is removed at the end. Set CAMPAIGN_BENCH_SIL_TRIALS to change the SIL budget run (default 10000).
# Issue 15.2: the same SIL run with both estimators, early stop (the default) and --full-window; with
# CAMPAIGN_BENCH_BASELINE=PATH (a sepnav binary of an older tree) also that binary on the same trials, so the ratio
# is measured in one run (CAMPAIGN_BENCH_BASELINE_TRIALS, default 2000: cost is linear in trials).
set -euo pipefail
build=${1:?build dir}
here=$(cd "$(dirname "$0")/../.." && pwd)
sc="$here/sim/scenarios/campaign"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cmake --build "$build" -j2 --target sepnav >/dev/null
sepnav="$build/bin/sepnav"
echo "load average at start: $(cut -d' ' -f1-3 /proc/loadavg)"

timed() {  # label trials command...
  local label=$1 n=$2; shift 2
  local t0 t1
  t0=$(date +%s.%N); "$@" >/dev/null; t1=$(date +%s.%N)
  python3 -c "w=$t1-$t0; print(f'$label: $n trials in {w:.2f} s wall, {$n/w:.1f} trials/s')"
}

for case in spin_sep3 aero_dx010_sep3; do  # default step (2 s)
  for n in 1000 10000; do
    timed "cone $case, default 2 s step, 2 jobs" $n "$sepnav" campaign --scenario "$sc/$case.toml" --trials $n --jobs 2 \
      --estimator cone --quiet --out "$tmp/$case-$n"
  done
done
# The sampling step: a copy of the spin case with [campaign] cone_step_s = 1 (the SIL rate).
sed 's/^\[campaign\]$/[campaign]\ncone_step_s = 1.0/' "$sc/spin_sep3.toml" > "$tmp/spin_step1.toml"
timed "cone spin_sep3, 1 s step, 2 jobs" 10000 "$sepnav" campaign --scenario "$tmp/spin_step1.toml" --trials 10000 \
  --jobs 2 --estimator cone --quiet --out "$tmp/step1"
timed "cone spin_sep3, default 2 s step, 1 job" 2000 "$sepnav" campaign --scenario "$sc/spin_sep3.toml" --trials 2000 --jobs 1 \
  --estimator cone --quiet --out "$tmp/j1"

# SIL estimator: the budget run (10^4 one-orbit trials at 1 Hz, 2 jobs), a tenth of it (growth with trials) and
# the same tenth at 2 Hz (growth with the epoch rate). CAMPAIGN_BENCH_SIL_TRIALS changes the budget run's size.
nsil=${CAMPAIGN_BENCH_SIL_TRIALS:-10000}
nsmall=$(( nsil / 10 > 0 ? nsil / 10 : 1 ))
timed "sil spin_sep3, 1 Hz, one orbit, 2 jobs" $nsmall "$sepnav" campaign --scenario "$sc/spin_sep3.toml" --trials $nsmall \
  --jobs 2 --estimator sil --quiet --out "$tmp/sil1small"
sed 's/^\[campaign\]$/[receiver]\nrate_hz = 2.0\n\n[campaign]/' "$sc/spin_sep3.toml" > "$tmp/spin_2hz.toml"
timed "sil spin_sep3, 2 Hz, one orbit, 2 jobs" $nsmall "$sepnav" campaign --scenario "$tmp/spin_2hz.toml" --trials $nsmall \
  --jobs 2 --estimator sil --quiet --out "$tmp/sil2"
timed "sil spin_sep3, 1 Hz, one orbit, 2 jobs (budget: 10^4 in 600 s)" $nsil "$sepnav" campaign --scenario "$sc/spin_sep3.toml" \
  --trials $nsil --jobs 2 --estimator sil --quiet --out "$tmp/sil1"
# Issue 15.2: both estimators, the early stop against the whole window and against an older binary.
timed "both estimators spin_sep3, 1 Hz, early stop, 2 jobs (budget: 10^4 in 150 s)" $nsil "$sepnav" campaign \
  --scenario "$sc/spin_sep3.toml" --trials $nsil --jobs 2 --estimator both --quiet --out "$tmp/both"
nbase=${CAMPAIGN_BENCH_BASELINE_TRIALS:-2000}
timed "both estimators spin_sep3, 1 Hz, --full-window, 2 jobs" $nbase "$sepnav" campaign \
  --scenario "$sc/spin_sep3.toml" --trials $nbase --jobs 2 --estimator both --quiet --full-window --out "$tmp/bothfw"
if [ -n "${CAMPAIGN_BENCH_BASELINE:-}" ]; then
  timed "both estimators spin_sep3, 1 Hz, baseline $CAMPAIGN_BENCH_BASELINE, 2 jobs" $nbase "$CAMPAIGN_BENCH_BASELINE" \
    campaign --scenario "$sc/spin_sep3.toml" --trials $nbase --jobs 2 --estimator both --quiet --out "$tmp/bothbase"
fi
echo "load average at end: $(cut -d' ' -f1-3 /proc/loadavg)"
