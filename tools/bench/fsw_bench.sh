#!/usr/bin/env bash
# Flight-module budget (issue 3 "Budget"): Cortex-M7 / M4F -Os text of libsepnav_fsw.a and of the probe firmware,
# one navigation state (g_state in fsw_size_probe.elf), worst stack of the entry points (GCC -fstack-usage /
# -fcallgraph-info: entry frame plus the deepest callee chain, tools/sepnav_tools/fsw_stack.py, plus the libm leaf read from
# the ELF's prologues), and host instructions of one cold-start epoch with 12 satellites (valgrind callgrind,
# --toggle-collect=fsw_nav_step, LD_BIND_NOW so symbol binding is not counted).
#   tools/bench/fsw_bench.sh BUILD_DIR      (make bench; needs make cross-cortex-m7 cross-cortex-m4f first)
set -u
build=${1:?build dir}
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
rc=0

# The state budget: 17 KiB for the default build (four systems, 48 channels: 17,240 B, issue 16), 8 KiB for the
# GPS + GLONASS configuration FSW_MAX_CHANNELS=24;FSW_KEP_EPH_SLOTS=0;FSW_MAX_OFFSET_UNKNOWNS=1 (8,024 B).
echo "### fsw budget (limits: text <= 32768 B, state <= 17408 B with the four systems and 48 channels (8192 B with FSW_MAX_CHANNELS=24;FSW_KEP_EPH_SLOTS=0), stack <= 2048 B on Cortex-M7 -Os; epoch <= 300000 Ir)"
printf '%-11s %12s %12s %10s %12s %12s\n' target lib_text probe_text state stack_module stack_libm
for t in cortex-m7 cortex-m4f; do
  d="$build/cross/$t"
  lib="$d/lib/libsepnav_fsw.a"; elf="$d/bin/fsw_size_probe.elf"
  if [ ! -f "$lib" ] || [ ! -f "$elf" ]; then
    echo "$t: not built (run: make cross-$t)"; rc=1; continue
  fi
  lib_text=$(arm-none-eabi-size -t "$lib" | awk '/\(TOTALS\)/ {print $1}')
  probe_text=$(arm-none-eabi-size "$elf" | awk 'NR==2 {print $1}')
  state=$((16#$(arm-none-eabi-nm -S "$elf" | awk '$4=="g_state" {print $2}')))
  stack=$("$root/.venv/bin/python" -m sepnav_tools.fsw_stack "$d/fsw" | awk '{print $2}' | sort -n | tail -1)
  libm=$("$root/.venv/bin/python" -m sepnav_tools.fsw_stack --libm "$elf" arm-none-eabi-objdump | awk -F': ' 'NR==1 {print $2}' | tr -d ' B')
  printf '%-11s %12s %12s %10s %12s %12s\n' "$t" "$lib_text" "$probe_text" "$state" "$stack" "$libm"
  if [ "$t" = cortex-m7 ]; then
    [ "$lib_text" -le 32768 ] || { echo "  over budget: text"; rc=1; }
    [ "$state" -le 17408 ] || { echo "  over budget: state"; rc=1; }
    [ $((stack + libm)) -le 2048 ] || { echo "  over budget: stack"; rc=1; }
  fi
done
echo "worst stack paths (Cortex-M7):"
[ -d "$build/cross/cortex-m7/fsw" ] && "$root/.venv/bin/python" -m sepnav_tools.fsw_stack "$build/cross/cortex-m7/fsw" | sed 's/^/  /'
[ -f "$build/cross/cortex-m7/bin/fsw_size_probe.elf" ] && \
  "$root/.venv/bin/python" -m sepnav_tools.fsw_stack --libm "$build/cross/cortex-m7/bin/fsw_size_probe.elf" arm-none-eabi-objdump | sed 's/^/  /'

# Host epoch cost. The bench executable comes from the main build; if that tree cannot build it (another area
# broken), a private flight-module-only tree is used.
bench="$build/bin/fsw_bench_epoch"
if ! cmake --build "$build" --target fsw_bench_epoch >/dev/null 2>&1; then
  alt="$build/fsw-bench"
  cmake -S "$root" -B "$alt" -G Ninja -DSEPNAV_FSW_ONLY=ON -DSEPNAV_BUILD_TESTS=OFF \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null && cmake --build "$alt" --target fsw_bench_epoch >/dev/null || rc=1
  bench="$alt/bin/fsw_bench_epoch"
fi
if ! command -v valgrind >/dev/null; then echo "valgrind missing"; exit 1; fi
out=$(mktemp -d)
for mode in cold warm; do
  LD_BIND_NOW=1 valgrind --tool=callgrind --toggle-collect=fsw_nav_step --callgrind-out-file="$out/$mode.cg" \
    "$bench" "$mode" >"$out/$mode.txt" 2>/dev/null || { echo "fsw_bench_epoch $mode failed"; rc=1; }
  ir=$(awk '/^summary:/ {print $2}' "$out/$mode.cg")
  epochs=1; [ "$mode" = warm ] && epochs=31
  echo "host epoch ($mode start, 12 GPS satellites, $(head -c 200 "$out/$mode.txt" | cut -d, -f4- | tr -d '\n')):" \
       "$((ir / epochs)) instructions per epoch ($ir over $epochs)"
  if [ "$mode" = cold ] && [ "$ir" -gt 300000 ]; then echo "  over budget: epoch"; rc=1; fi
done
cut -d, -f1 "$out/cold.txt"
rm -rf "$out"
exit $rc
