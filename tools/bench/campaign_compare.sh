#!/usr/bin/env bash
# Issue 15.2: several sepnav binaries (trees built with the same flags, e.g. `git worktree add ../old REV` and
# `cmake --preset host -B ../old/build && cmake --build ../old/build --target sepnav`) on the same campaign in one
# run, so their ratio is measured on one machine in one sitting: spin_sep3, 1 Hz, one orbit, both estimators on 2 jobs
# (CAMPAIGN_COMPARE_TRIALS, default 2000) and the cone estimator alone on 1 job, then the first binary on 10^4
# trials (CAMPAIGN_COMPARE_BIG, default 10000; 0 skips it). Cone rows are compared byte for byte with the first.
#   tools/bench/campaign_compare.sh NEW_SEPNAV [OLD_SEPNAV ...]
set -euo pipefail
[ $# -ge 1 ] || { echo "usage: $0 NEW_SEPNAV [OLD_SEPNAV ...]" >&2; exit 2; }
here=$(cd "$(dirname "$0")/../.." && pwd)
sc="$here/sim/scenarios/campaign/spin_sep3.toml"
n=${CAMPAIGN_COMPARE_TRIALS:-2000}
big=${CAMPAIGN_COMPARE_BIG:-10000}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
echo "start $(date -u +%FT%TZ), load $(cut -d' ' -f1-3 /proc/loadavg), $(nproc) cores"
run() {  # label trials estimator jobs binary
  local t0 t1
  t0=$(date +%s.%N)
  "$5" campaign --scenario "$sc" --trials "$2" --jobs "$4" --estimator "$3" --quiet --out "$tmp/$1" >/dev/null 2>&1 || true
  t1=$(date +%s.%N)
  python3 -c "w=$t1-$t0; print(f'$1: $2 trials {w:.2f} s, {1000*w/$2:.1f} s per 1000')"
}
i=0
for b in "$@"; do run "cone-$i" "$n" cone 1 "$b"; i=$((i + 1)); done
for j in $(seq 1 $((i - 1))); do
  cmp -s "$tmp/cone-0/trials.csv" "$tmp/cone-$j/trials.csv" && echo "cone rows of binary $j identical to binary 0" ||
    echo "cone rows of binary $j differ from binary 0"
done
i=0
for b in "$@"; do run "both-$i" "$n" both 2 "$b"; i=$((i + 1)); done
[ "$big" -gt 0 ] && run "both-0-big" "$big" both 2 "$1"
echo "end $(date -u +%FT%TZ), load $(cut -d' ' -f1-3 /proc/loadavg)"
