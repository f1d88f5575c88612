#!/bin/sh
# The firmware tests' input streams, cut from a committed golden stream (no binary is committed
# for them):
#   make_inputs.sh RATES_BIN FRAMES OUT_DIR
# writes OUT_DIR/clean.bin, the first FRAMES 32-byte frames of RATES_BIN (rate frames with the
# seed's noise and spikes), and OUT_DIR/faulty.bin, the same frames with link faults at fixed
# places (frame numbers from 0; FRAMES must be at least 1000):
#   before frame 150  a 37-byte garbage burst holding two false syncs (A5 5A)
#   frame 300         one payload byte inverted: a CRC error, the frame is lost
#   frames 450, 451   dropped: a gap of two in the sequence counter
#   frame 600         cut after 17 bytes, frame 601 follows at once
#   before frame 750  five bytes A5 A5 A5 5A 00: a sync with a frame's worth of garbage after it
#   frame 900         dropped
# The tools are dd, od and printf, so the bytes are the same on every POSIX host.
set -eu

if [ "$#" -ne 3 ]; then
  echo "usage: make_inputs.sh RATES_BIN FRAMES OUT_DIR" >&2
  exit 2
fi
src=$1
frames=$2
out=$3
if [ "$frames" -lt 1000 ]; then
  echo "make_inputs.sh: FRAMES must be at least 1000" >&2
  exit 2
fi
size=$(wc -c < "$src")
if [ "$size" -lt $((frames * 32)) ]; then
  echo "make_inputs.sh: $src has fewer than $frames frames" >&2
  exit 2
fi
mkdir -p "$out"

# frames FIRST END: frames FIRST .. END-1 of the source.
frames() {
  if [ "$2" -gt "$1" ]; then
    dd if="$src" bs=32 skip="$1" count=$(($2 - $1)) status=none
  fi
}

# bytes OCTAL...: the given bytes, in octal.
bytes() {
  for b in "$@"; do
    printf "\\$b"
  done
}

# inverted FRAME OFFSET: the frame with its byte at OFFSET inverted.
inverted() {
  start=$(($1 * 32))
  value=$(od -An -tu1 -j $((start + $2)) -N1 "$src" | tr -d ' ')
  dd if="$src" bs=1 skip="$start" count="$2" status=none
  printf "\\$(printf '%03o' $((255 - value)))"
  dd if="$src" bs=1 skip=$((start + $2 + 1)) count=$((31 - $2)) status=none
}

frames 0 "$frames" > "$out/clean.bin.tmp"
mv "$out/clean.bin.tmp" "$out/clean.bin"

{
  frames 0 150
  # 37 bytes: noise, a false sync, noise, another false sync.
  bytes 001 377 245 000 132 245 132 021 042 063 104 125 146 167 210 231 252 273 314 335 356 377 \
    245 132 245 000 000 000 000 000 017 036 055 074 113 132 151
  frames 150 300
  inverted 300 10
  frames 301 450
  frames 452 600
  dd if="$src" bs=1 skip=$((600 * 32)) count=17 status=none
  frames 601 750
  bytes 245 245 245 132 000
  frames 750 900
  frames 901 "$frames"
} > "$out/faulty.bin.tmp"
mv "$out/faulty.bin.tmp" "$out/faulty.bin"
