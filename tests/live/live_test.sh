#!/usr/bin/env bash
# agtrack live + agtrack plant on 127.0.0.1 (ctest). Usage: live_test.sh AGTRACK FUZZ_SENDER CASE
#   loopback: plant and live for 10 s of the default scenario; both exit 0 and the plant's
#             steady-state error (5-10 s) is within 3x of the in-process run's.
#   kill:     the plant is killed after 3 s; live stops within timeout_s + one period and
#             exits 0 after give_up_s.
#   signal:   SIGTERM to the plant and SIGINT to live: both exit 0 with complete outputs.
#   fuzz:     1000 malformed messages; live does not crash and counts every one as dropped.
# Every process runs under `timeout`, so the test stops by itself.
set -euo pipefail
app=$1 sender=$2 case=$3
work=$(mktemp -d /tmp/agtrack_live_XXXXXX)
trap 'kill $(jobs -p) 2>/dev/null || true; rm -rf "$work"' EXIT

# Three loopback ports nobody listens on.
free_port() {
  local p
  for _ in $(seq 50); do
    p=$((20000 + RANDOM % 40000))
    if ! (exec 3<>"/dev/tcp/127.0.0.1/$p") 2>/dev/null; then echo "$p"; return; fi
  done
  echo "no free port" >&2; exit 1
}
pp=$(free_port) tp=$(free_port) cp=$(free_port)
endpoints="127.0.0.1:$pp,127.0.0.1:$tp,127.0.0.1:$cp"
common=(--set "live.pose_endpoint=127.0.0.1:$pp" --set "live.target_endpoint=127.0.0.1:$tp"
        --set "live.command_endpoint=127.0.0.1:$cp" --set output.plots=false
        --set output.rawlog=false --set output.record_timing=false)
metric() { sed -n "s/^ *\"$2\": \([^,]*\),\{0,1\}$/\1/p" "$1/metrics.json"; }
fail() { echo "FAIL: $*"; cat "$work"/*.err 2>/dev/null || true; exit 1; }

case $case in
loopback)
  ss=(--set simulation.duration_s=10 --set metrics.steady_state_start_s=5)
  timeout 35 "$app" live "${common[@]}" "${ss[@]}" --set live.give_up_s=1 --out "$work/live" \
    >"$work/live.out" 2>"$work/live.err" &
  live=$!
  sleep 0.2
  timeout 30 "$app" plant "${common[@]}" "${ss[@]}" --out "$work/plant" \
    >"$work/plant.out" 2>"$work/plant.err" || fail "plant exited with $?"
  wait "$live" || fail "live exited with $?"
  "$app" run "${common[@]}" "${ss[@]}" --quiet --out "$work/inproc" >/dev/null
  live_ss=$(metric "$work/plant" rms_position_error_m_ss)
  sim_ss=$(metric "$work/inproc" rms_position_error_m_ss)
  steps=$(metric "$work/plant" steps) cmds=$(metric "$work/plant" commands_received)
  echo "steady-state rms error: live $live_ss m, in-process $sim_ss m"
  echo "live: deadline_misses $(metric "$work/live" deadline_misses)," \
       "latency_p99_s $(metric "$work/live" latency_p99_s)," \
       "dropped_total $(metric "$work/live" dropped_total), plant: $cmds commands in $steps periods"
  awk -v a="$live_ss" -v b="$sim_ss" 'BEGIN { exit !(a > 0 && a <= 3 * b) }' ||
    fail "live steady-state error $live_ss m not within 3x of $sim_ss m"
  awk -v c="$cmds" -v s="$steps" 'BEGIN { exit !(c >= 0.9 * s) }' ||
    fail "the plant received $cmds commands in $steps periods"
  ;;
kill)
  timeout 20 "$app" live "${common[@]}" --set live.timeout_s=0.25 --set live.give_up_s=1.5 \
    --out "$work/live" >"$work/live.out" 2>"$work/live.err" &
  live=$!
  timeout 20 "$app" plant "${common[@]}" --out "$work/plant" >"$work/plant.out" \
    2>"$work/plant.err" &
  plant=$!
  for _ in $(seq 100); do grep -q ": tracking" "$work/live.err" && break; sleep 0.1; done
  sleep 2
  pkill -KILL -P "$plant"  # the plant itself, not its `timeout` wrapper
  killed=$(date +%s.%N)
  wait "$live" || fail "live exited with $?"
  took=$(awk -v a="$(date +%s.%N)" -v b="$killed" 'BEGIN { print a - b }')
  echo "live exited $took s after the plant was killed"
  [ "$(metric "$work/live" gave_up)" = 1 ] || fail "live did not give up"
  grep -q "stop command sent" "$work/live.err" || fail "no stop message on stderr"
  # The first stop after tracking began: the older of the two inputs (pose_age_s, target_age_s;
  # the plant sends both, so either may be the last to go stale) was past timeout_s by at most
  # one period.
  age=$(awk -F, 'NR > 1 && $16 == 0 { tracked = 1 }
                 tracked && $16 == 1 { print ($11 > $12 ? $11 : $12); exit }' \
    "$work/live/live.csv")
  echo "older input's age at the stop command: $age s (timeout_s 0.25 + period 0.02)"
  awk -v a="$age" 'BEGIN { exit !(a != "" && a > 0.25 && a <= 0.25 + 0.02 + 0.005) }' ||
    fail "stop came at an input age of '$age' s"
  awk -v t="$took" 'BEGIN { exit !(t >= 1.5 && t <= 3.5) }' || fail "live took $t s to exit"
  ;;
signal)
  # With --endpoints instead of the three --set, and every output on.
  outputs=(--endpoints "$endpoints" --set output.record_timing=false)
  timeout 20 "$app" live "${outputs[@]}" --out "$work/live" >"$work/live.out" \
    2>"$work/live.err" &
  live=$!
  timeout 20 "$app" plant "${outputs[@]}" --out "$work/plant" >"$work/plant.out" \
    2>"$work/plant.err" &
  plant=$!
  # Both run their loops (the plant publishes, so its handlers are in place) before the signals.
  for _ in $(seq 100); do grep -q ": tracking" "$work/live.err" && break; sleep 0.1; done
  sleep 1.5
  pkill -TERM -P "$plant"
  pkill -INT -P "$live"
  wait "$plant" || fail "plant exited with $? on SIGTERM"
  wait "$live" || fail "live exited with $? on SIGINT"
  grep -q "stopped by a signal" "$work/plant.out" || fail "plant: no signal message"
  grep -q "stopped by a signal" "$work/live.out" || fail "live: no signal message"
  # Complete outputs: metrics.json written last, run.csv with one row per period.
  for d in live plant; do
    rows=$(($(wc -l <"$work/$d/run.csv") - 1))
    steps=$(metric "$work/$d" steps)
    echo "$d: $rows rows, $steps steps"
    [ "$rows" = "${steps%.*}" ] && [ "$rows" -gt 50 ] || fail "$d: $rows rows for $steps steps"
    for f in run.rawlog config.ini plots/top_view.png; do
      [ -s "$work/$d/$f" ] || fail "$d: no $f"
    done
  done
  live_rows=$(($(wc -l <"$work/live/live.csv") - 1)) run_rows=$(($(wc -l <"$work/live/run.csv") - 1))
  [ "$live_rows" = "$run_rows" ] || fail "live: live.csv has $live_rows rows, run.csv $run_rows"
  ;;
fuzz)
  # live gives up give_up_s after its start (no message is valid), so the sender must start and
  # deliver all 1000 within it: 3 s instead of 1 s, now that the case shares the cores with other
  # tests (it failed once in a ctest -j3 run whose output was not kept; 12 runs under up to six
  # busy loops with 1 s passed, each delivering 1000 of 1000).
  timeout 20 "$app" live "${common[@]}" --set live.give_up_s=3 --out "$work/live" \
    >"$work/live.out" 2>"$work/live.err" &
  live=$!
  timeout 15 "$sender" "tcp://127.0.0.1:$pp" "tcp://127.0.0.1:$tp" 1000 7 ||
    fail "sender exited with $?"
  set +e
  wait "$live"
  rc=$?
  set -e
  # No valid input ever arrived: live gives up with exit code 1 (not a crash, not a timeout).
  [ "$rc" = 1 ] || fail "live exited with $rc"
  grep -q "without both a pose and a target" "$work/live.err" || fail "no give-up message"
  dropped=$(metric "$work/live" dropped_total)
  echo "dropped: $dropped of 1000"
  [ "$dropped" = 1000 ] || fail "dropped $dropped of 1000"
  [ "$(metric "$work/live" messages_pose)" = 0 ] || fail "a fuzz message was accepted"
  ;;
*) echo "unknown case $case"; exit 2 ;;
esac
echo PASS
