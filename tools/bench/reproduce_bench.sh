#!/usr/bin/env bash
# Issue 15.3: `make reproduce` from an empty cache, timed, for one or more build folders (trees built with the same
# flags, e.g. `git worktree add ../old REV` and `cmake --preset host -B ../old/build && cmake --build ../old/build
# --target sepnav`) in one run, so their ratio is measured on one machine in one sitting. Each build gets its own
# empty cache and report folder under a temporary directory; the reports of every build after the first are
# compared with the first one's (everything before the "## Run" section, and the figures byte for byte).
#   tools/bench/reproduce_bench.sh BUILD [OLD_BUILD ...]
# REPRODUCE_BENCH_KEEP=DIR: copy the first build's report folder (reproduction.md, figures) to DIR.
# REPRODUCE_BENCH_PLAN: full (default) or quick. `make bench` runs the quick plan for the build alone (the full
# plan takes minutes: run it by hand).
set -euo pipefail
[ $# -ge 1 ] || { echo "usage: $0 BUILD [OLD_BUILD ...]" >&2; exit 2; }
here=$(cd "$(dirname "$0")/../.." && pwd)
plan=${REPRODUCE_BENCH_PLAN:-full}
py="$here/.venv/bin/python"
[ -x "$py" ] || py=python3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
echo "start $(date -u +%FT%TZ), load $(cut -d' ' -f1-3 /proc/loadavg), $(nproc) cores, plan $plan"
i=0
for b in "$@"; do
  [ -x "$b/bin/sepnav" ] || { echo "$b/bin/sepnav: not built" >&2; exit 2; }
  t0=$(date +%s.%N)
  PYTHONPATH="$here/tools" "$py" -m sepnav_tools.reproduce --plan "$plan" --build "$b" --root "$here" \
    --cache "$tmp/cache-$i" --out "$tmp/report-$i" --jobs 2 >"$tmp/log-$i" 2>&1 ||
    { echo "build $i ($b): reproduce failed, last lines:"; tail -5 "$tmp/log-$i"; exit 1; }
  t1=$(date +%s.%N)
  python3 -c "w=$t1-$t0; print(f'build $i ($b): {w:.1f} s ({w/60:.1f} min) from an empty cache')"
  # The report's own per-step table (wall times of this invocation).
  sed -n '/^| step |/,/^$/p' "$tmp/report-$i/reproduction.md"
  i=$((i + 1))
done
for j in $(seq 1 $((i - 1))); do
  if cmp -s <(sed '/^## Run/,$d' "$tmp/report-0/reproduction.md") <(sed '/^## Run/,$d' "$tmp/report-$j/reproduction.md"); then
    echo "report of build $j identical to build 0's before its Run section"
  else
    echo "report of build $j differs from build 0's:"
    diff <(sed '/^## Run/,$d' "$tmp/report-0/reproduction.md") <(sed '/^## Run/,$d' "$tmp/report-$j/reproduction.md") | head -20
  fi
  if diff -rq "$tmp/report-0/figures" "$tmp/report-$j/figures" >/dev/null; then
    echo "figures of build $j byte-identical to build 0's ($(ls "$tmp/report-0/figures" | wc -l) files)"
  else
    echo "figures of build $j differ: $(diff -rq "$tmp/report-0/figures" "$tmp/report-$j/figures" | head -3)"
  fi
done
if [ -n "${REPRODUCE_BENCH_KEEP:-}" ]; then
  mkdir -p "$REPRODUCE_BENCH_KEEP" && cp -r "$tmp/report-0/." "$REPRODUCE_BENCH_KEEP/"
  echo "report of build 0 kept in $REPRODUCE_BENCH_KEEP"
fi
echo "end $(date -u +%FT%TZ), load $(cut -d' ' -f1-3 /proc/loadavg)"
