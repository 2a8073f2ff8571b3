#!/usr/bin/env bash
# `mpirun -n 2 --oversubscribe sepnav campaign` gives the same trials.csv and probabilities as the single-process
# run with the same seed (cone estimator, and both estimators with a short SIL window), and resumes; the cone memo
# written by both ranks serves a single process.
# Arguments: the sepnav executable, the scenario folder, a scratch folder.
set -euo pipefail
sepnav=$1 scenarios=$2 tmp=$3/mpi
rm -rf "$tmp"; mkdir -p "$tmp"
if [ "$(id -u)" = 0 ]; then export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1; fi
# Open MPI keeps allocations to exit; under the sanitizer build (make sanitize) that is not our leak.
mpirun=(env "ASAN_OPTIONS=${ASAN_OPTIONS:-}:detect_leaks=0" mpirun -n 2 --oversubscribe)
fail() { echo "FAIL: $*"; exit 1; }
# Under the sanitizers (SEPNAV_SANITIZE=1 from `make sanitize`) the same comparisons on fewer trials: 80/50/4
# trials take longer than the test's limit there; 16/10/2 still split, resume and merge over both ranks.
n_all=80 n_first=50 n_sil=4
if [ -n "${SEPNAV_SANITIZE:-}" ]; then n_all=16 n_first=10 n_sil=2; fi
probs() { python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['probabilities'])" "$1"; }

sc="$scenarios/campaign/spin_sep3.toml"
"$sepnav" campaign --scenario "$sc" --trials $n_all --jobs 1 --seed 11 --out "$tmp/single" --quiet >/dev/null
"${mpirun[@]}" "$sepnav" campaign --scenario "$sc" --trials $n_first --jobs 1 --seed 11 --out "$tmp/mpi" --quiet >/dev/null
# Extend under MPI: n_first resumed, the rest computed over the ranks.
"${mpirun[@]}" "$sepnav" campaign --scenario "$sc" --trials $n_all --jobs 1 --seed 11 --out "$tmp/mpi" --quiet >/dev/null
cmp "$tmp/single/trials.csv" "$tmp/mpi/trials.csv" || fail "cone trials.csv differs between 1 process and 2 ranks"
[ "$(probs "$tmp/single/summary.json")" = "$(probs "$tmp/mpi/summary.json")" ] || fail "cone probabilities differ"

# The cone memo under MPI: each rank writes its own file; a single process then takes every trial from them and
# its rows are the same.
"${mpirun[@]}" "$sepnav" campaign --scenario "$sc" --trials $n_first --jobs 1 --seed 11 --out "$tmp/mpi_memo" \
  --cone-memo "$tmp/memo" --quiet >/dev/null
[ "$(find "$tmp/memo" -name '*.conememo' | wc -l)" = 2 ] || fail "expected one memo file per rank: $(find "$tmp/memo")"
"$sepnav" campaign --scenario "$sc" --trials $n_first --jobs 2 --seed 11 --out "$tmp/memo_single" \
  --cone-memo "$tmp/memo" 2>"$tmp/memo_single.err" >/dev/null
grep -q "$n_first trials' critical cosines taken from it ($n_first kept there), 0 computed" "$tmp/memo_single.err" ||
  fail "the single process did not take every trial from the ranks' memo: $(cat "$tmp/memo_single.err")"
cmp "$tmp/mpi_memo/trials.csv" "$tmp/memo_single/trials.csv" || fail "trials.csv differs with the memo"
head -$((n_first + 1)) "$tmp/single/trials.csv" | cmp - "$tmp/memo_single/trials.csv" || fail "memo rows differ from the run without it"

printf '[satellite]\nstatic_stability = 0.0\n[sil]\nduration_s = 120.0\n' > "$tmp/sil.toml"
"$sepnav" campaign --scenario "$tmp/sil.toml" --trials $n_sil --jobs 2 --estimator both --out "$tmp/sil_single" --quiet >/dev/null
"${mpirun[@]}" "$sepnav" campaign --scenario "$tmp/sil.toml" --trials $n_sil --jobs 1 --estimator both --out "$tmp/sil_mpi" --quiet >/dev/null
cmp "$tmp/sil_single/trials.csv" "$tmp/sil_mpi/trials.csv" || fail "SIL trials.csv differs between 1 process and 2 ranks"
echo "mpi campaign: identical to the single-process run"
