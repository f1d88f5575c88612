#!/bin/sh
# End-to-end run of the real-time programs through a pty pair:
#   pty_e2e.sh SINS CHECK SCENARIO WORKDIR SECONDS [FAULTS]
# `sins imu-emulator --pty` streams SECONDS of SCENARIO (with FAULTS, e.g. corrupt=5,drop=5,
# garbage=2) at 1 kHz into a pty it creates; `sins rt` runs the cycle on the pty's other end.
# Then the bytes the emulator sent go through `sins navigate --nav-frames` offline, and CHECK
# (rt_e2e_check) compares the two solutions step by step and the counters with the faults.
# Both navigate with a fixed height, since the link carries no external height for "damped".
set -eu
if [ "$#" -lt 5 ]; then
  echo "usage: pty_e2e.sh SINS CHECK SCENARIO WORKDIR SECONDS [FAULTS]" >&2
  exit 2
fi
sins=$1 check=$2 scenario=$3 work=$4 seconds=$5 faults=${6:-}
rm -rf "$work"
mkdir -p "$work"

"$sins" -q imu-emulator --pty "$work/pty" --scenario "$scenario" --duration "$seconds" \
  --faults "$faults" --record "$work/sent.bin" --fault-log "$work/faults.json" \
  2>"$work/emulator.log" &
emulator=$!

# The emulator writes the pty's path once the pair exists.
tries=0
while [ ! -s "$work/pty" ]; do
  tries=$((tries + 1))
  if [ "$tries" -gt 300 ] || ! kill -0 "$emulator" 2>/dev/null; then
    echo "pty_e2e: the emulator did not create its pty:" >&2
    cat "$work/emulator.log" >&2
    kill "$emulator" 2>/dev/null || true
    exit 1
  fi
  sleep 0.1
done

status=0
"$sins" rt --tty "$(cat "$work/pty")" --scenario "$scenario" --height fixed --output "$work/rt.bin" \
  --stats "$work/rt.json" --idle-exit 1 --duration $((seconds + 120)) 2>"$work/rt.log" || status=$?
wait "$emulator" || status=$?
tail -n 1 "$work/rt.log"
if [ "$status" -ne 0 ]; then
  echo "pty_e2e: a program failed (status $status):" >&2
  cat "$work/emulator.log" "$work/rt.log" >&2
  exit 1
fi

"$sins" -q navigate "$work/sent.bin" --scenario "$scenario" --height fixed -o "$work/offline" --nav-frames
exec "$check" "$work/rt.bin" "$work/rt.json" "$work/offline/nav-frames.bin" \
  "$work/offline/cycle-counts.json" "$work/faults.json"
