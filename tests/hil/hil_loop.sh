#!/usr/bin/env bash
# HIL stub loop end to end, inside tools/netns_run: simulator -> LCM -> hil_stub -> UBX on a pty -> fsw_target ->
# NAV-PVT/SEPNAV-FIX/NMEA -> hil_stub -> LCM -> assessor. Compares the trial result with the LCM-node SIL of the same
# seed (in-process, memq): same epochs, every epoch answered, same feasibility, fix errors within what the UBX
# quantization explains.
#   hil_loop.sh BUILD_DIR SOURCE_DIR [DURATION_S] [BAUD] [pty|device]
# pty (default): hil_stub creates the pseudo-terminal. device: both programs open serial devices with --device
# (termios raw 8N1 at BAUD), joined by a null-modem relay between two pseudo-terminals (tests/hil/null_modem.py).
set -u
build=${1:?build dir}; root=${2:?source dir}; duration=${3:-240}; baud=${4:-921600}; mode=${5:-pty}
tmp=$(mktemp -d); pids=()
cleanup() {
  for p in "${pids[@]}"; do kill -TERM "$p" 2>/dev/null || true; done
  for p in "${pids[@]}"; do wait "$p" 2>/dev/null || true; done
  rm -rf "$tmp"
}
trap cleanup EXIT
fail=0; pass=0
check() { if eval "$2"; then pass=$((pass+1)); echo "ok: $1"; else fail=$((fail+1)); echo "FAILED: $1"; fi; }
url="udpm://239.255.76.67:7667?ttl=0"

if [ "$mode" = device ]; then
  python3 "$root/tests/hil/null_modem.py" "$tmp/ends" 2>"$tmp/modem.err" & pids+=($!)
  for _ in $(seq 50); do [ -s "$tmp/ends" ] && break; sleep 0.1; done
  check "null-modem pair created" '[ -s "$tmp/ends" ]'
  host_dev=$(sed -n 1p "$tmp/ends"); target_dev=$(sed -n 2p "$tmp/ends")
  "$build/bin/hil_stub" --lcm "$url" --device "$host_dev" --baud "$baud" >/dev/null 2>"$tmp/stub.err" & stub=$!; pids+=($stub)
else
  "$build/bin/hil_stub" --lcm "$url" --baud "$baud" --pty-path-file "$tmp/pty" >/dev/null 2>"$tmp/stub.err" & stub=$!; pids+=($stub)
  for _ in $(seq 50); do [ -s "$tmp/pty" ] && break; sleep 0.1; done
  check "hil_stub created a pty" '[ -s "$tmp/pty" ]'
  target_dev=$(cat "$tmp/pty")
fi
"$build/bin/fsw_target" --device "$target_dev" --baud "$baud" 2>"$tmp/target.err" & target=$!; pids+=($target)
"$build/bin/sepnav" assess --lcm "$url" --quiet 2>/dev/null & pids+=($!)
sleep 0.5
timeout 900 "$build/bin/sepnav" sil --lcm "$url" --trials 1 --seed 11 --duration "$duration" --json >"$tmp/hil.json" 2>"$tmp/hil.err"
rc=$?
check "HIL run exits 0 (rc $rc)" '[ $rc = 0 ]'
"$build/bin/sepnav" sil --trials 1 --seed 11 --duration "$duration" --json >"$tmp/memq.json" 2>/dev/null
check "reference in-process run exits 0" '[ $? = 0 ]'
for p in "${pids[@]}"; do kill -TERM "$p" 2>/dev/null; done
wait "$target"; rc_target=$?
wait "$stub"; rc_stub=$?
for p in "${pids[@]}"; do wait "$p" 2>/dev/null; done
pids=()
check "fsw_target stopped cleanly on SIGTERM (rc $rc_target)" '[ $rc_target = 0 ]'
check "hil_stub stopped cleanly on SIGTERM (rc $rc_stub)" '[ $rc_stub = 0 ]'
echo "--- hil_stub:"; cat "$tmp/stub.err"; echo "--- fsw_target:"; cat "$tmp/target.err"
echo "--- HIL result:"; cat "$tmp/hil.json"; echo "--- LCM-node result:"; cat "$tmp/memq.json"
python3 - "$tmp/hil.json" "$tmp/memq.json" <<'PY' > "$tmp/cmp.txt" 2>&1
import json, sys
h = json.loads(open(sys.argv[1]).readline()); m = json.loads(open(sys.argv[2]).readline())
cells = [(p, w) for p in ("limited", "full") for w in ("hot", "warm", "cold")]
ok = [("same epochs (%d)" % h["epochs"], h["epochs"] == m["epochs"] and h["epochs"] > 0),
      ("every epoch answered", h["solutions"] == h["epochs"] and h["missed_epochs"] == 0)]
ok.append(("same success flags", all(h[p][w]["success"] == m[p][w]["success"] for p, w in cells)))
ok.append(("same first feasible times", all(h[p][w]["first_feasible_s"] == m[p][w]["first_feasible_s"] for p, w in cells)))
ff = max(abs(h[p][w]["feasible_fraction"] - m[p][w]["feasible_fraction"]) for p, w in cells)
ok.append(("feasible fractions within 1 %% (max diff %.4f)" % ff, ff <= 0.01))
d = [abs(h[p][w]["error_rms_m"] - m[p][w]["error_rms_m"]) for p, w in cells
     if h[p][w]["error_rms_m"] >= 0 and m[p][w]["error_rms_m"] >= 0]
dm = max(d) if d else 0.0
ok.append(("fix rms errors within 0.5 m of the LCM node (max diff %.4f m over %d cells)" % (dm, len(d)), dm <= 0.5))
for name, good in ok:
    print(("ok: " if good else "FAILED: ") + name)
PY
[ "$(grep -c '^ok\|^FAILED' "$tmp/cmp.txt")" = 6 ] || echo "FAILED: comparison script" >> "$tmp/cmp.txt"
cat "$tmp/cmp.txt"
pass=$((pass + $(grep -c '^ok' "$tmp/cmp.txt"))); fail=$((fail + $(grep -c '^FAILED' "$tmp/cmp.txt")))
check "hil_stub reported no encode errors" 'grep -q " 0 encode errors" "$tmp/stub.err"'
check "hil_stub read NMEA sentences with valid checksums" 'grep -Eq "NMEA GGA [1-9][0-9]* RMC [1-9][0-9]* GSA [1-9][0-9]* bad 0 \(checksum rejects 0\)" "$tmp/stub.err"'
check "NAV-SAT channel status each epoch, svUsed agreeing with SEPNAV-FIX" 'grep -Eq "channel status [1-9][0-9]* \(svUsed mismatches 0\)" "$tmp/stub.err"'
check "GPGSV and GLGSV each epoch, agreeing with NAV-SAT (in view, ids, elevation/azimuth, SNR)" 'grep -Eq "GSV GP [1-9][0-9]* GL [1-9][0-9]* \(NAV-SAT mismatches 0\)" "$tmp/stub.err"'
check "NAV-SAT residuals of the fix group present, RMS below 20 m" 'sed -nE "s/.*NAV-SAT residuals ([0-9]+) rms ([0-9.]+) m.*/\1 \2/p" "$tmp/stub.err" | awk "{ ok = (\$1 > 0 && \$2 < 20) } END { exit !ok }"'
check "the target dropped nothing" 'grep -q "dropped unknown 0 decode 0 no-time 0 eph 0 epoch 0 output 0" "$tmp/target.err"'
echo "$pass passed, $fail failed"
[ $fail = 0 ]
