#!/bin/sh
# Cortex-M4 core-cycle estimates of the cycle-cost firmware's measured cycles
# (firmware/cycle_cost), one firmware ELF per preset:
#
#   estimate.sh [-t TOOL] [-o DIR] [-j N] [-L] [-x TOOL-OPTIONS] ELF...
#
# Each ELF runs under toolchains/cortex-m4/run-qemu.sh with SINS_QEMU_ICOUNT=8 (exact instruction
# counts) and SINS_QEMU_LOG, which has qemu trace every translation block and its executions
# (-d in_asm,exec,nochain) into a FIFO that sins_m4_estimate reads as it is written. The tool
# takes the addresses of sins_cost_measured_begin and sins_cost_measured_end from the ELF's symbol
# table (nm) and the program's `cycle` lines from its standard output, and prints:
#
#   estimate PRESET SCHEME MOTION ARRIVAL instructions=N cycles=C   one per cycle line
#   check ...                                                         N equals whole=, the markers
#   worst PRESET SCHEME case=... cycles=C time_us=... headroom=...    per scheme, with its mix
#
# after the model (`model` lines: the instruction classes, their cycles, the TRM tables).
#
#   -t TOOL   the sins_m4_estimate program (default: $SINS_M4_ESTIMATE, else compiled from
#             m4_estimate.cpp with ${CXX:-c++} into the work directory)
#   -o DIR    keep each ELF's program output (PRESET.out) and estimate (PRESET.estimate) in DIR
#             (default: a temporary directory, removed at the end)
#   -j N      run up to N ELFs at once (default 1; each run takes one core for qemu)
#   -L        write the traces to DIR/PRESET.trace (regular files, kept; several GB for f64)
#             instead of FIFOs
#   -x OPTS   options for sins_m4_estimate, as one word list (for example "--refill 2"):
#             --refill P, --div D, --it I, --clock-mhz F, --period-us T, --regions, --mnemonics
#
# qemu is given a copy of the ELF without its symbol table (${OBJCOPY:-arm-none-eabi-objcopy}
# --strip-all): the trace lines then carry no symbol names, a third of their length; the code and
# the program's output are unchanged. The status is nonzero if a run or a check fails.
set -eu

here=$(cd "$(dirname "$0")" && pwd)
run_qemu=${RUN_QEMU:-$here/../../toolchains/cortex-m4/run-qemu.sh}
nm=${NM:-arm-none-eabi-nm}
objcopy=${OBJCOPY:-arm-none-eabi-objcopy}

tool=${SINS_M4_ESTIMATE:-}
outdir=
jobs=1
trace_files=0
tool_options=
while getopts t:o:j:x:L opt; do
  case $opt in
    t) tool=$OPTARG ;;
    o) outdir=$OPTARG ;;
    j) jobs=$OPTARG ;;
    x) tool_options=$OPTARG ;;
    L) trace_files=1 ;;
    *)
      echo "usage: estimate.sh [-t TOOL] [-o DIR] [-j N] [-L] [-x TOOL-OPTIONS] ELF..." >&2
      exit 2
      ;;
  esac
done
shift $((OPTIND - 1))
if [ "$#" -eq 0 ]; then
  echo "estimate.sh: no firmware ELF given" >&2
  exit 2
fi
elfs=
for elf in "$@"; do
  case $elf in
    *" "*)
      echo "estimate.sh: an ELF path contains a space: $elf" >&2
      exit 2
      ;;
  esac
  if [ ! -f "$elf" ]; then
    echo "estimate.sh: no such file: $elf" >&2
    exit 2
  fi
  elfs="$elfs $elf"
done
if [ "$trace_files" -eq 1 ] && [ -z "$outdir" ]; then
  echo "estimate.sh: -L needs -o DIR to keep the traces in" >&2
  exit 2
fi

if [ -n "$outdir" ]; then
  mkdir -p "$outdir"
  work=$(cd "$outdir" && pwd)
else
  work=$(mktemp -d "${TMPDIR:-/tmp}/sins-m4-estimate.XXXXXX")
  trap 'rm -rf "$work"' EXIT
  trap 'exit 143' INT TERM
fi

if [ -z "$tool" ]; then
  tool=$work/sins_m4_estimate
  ${CXX:-c++} -std=c++20 -O2 -o "$tool" "$here/m4_estimate.cpp"
fi

now() { date +%s.%N; }
elapsed() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.1f", b - a }'; }

# One ELF: the run under qemu, the trace read as it is written. Writes NAME.out (the program's
# output), NAME.estimate (the tool's) and NAME.status ("qemu-status tool-status seconds").
run_one() {
  elf=$1
  name=$(basename "$elf")
  t0=$(now)
  begin=$("$nm" "$elf" | awk '$3 == "sins_cost_measured_begin" { print $1 }')
  end=$("$nm" "$elf" | awk '$3 == "sins_cost_measured_end" { print $1 }')
  if [ -z "$begin" ] || [ -z "$end" ]; then
    echo "estimate.sh: $elf has no sins_cost_measured_begin/end symbols" >&2
    echo "2 2 0" > "$work/$name.status"
    return
  fi
  # The function symbols, for the instructions per function of the worst cycles.
  symbols=$work/$name.symbols
  "$nm" -S -C --defined-only "$elf" > "$symbols"
  image=$work/$name.stripped
  if ! "$objcopy" --strip-all "$elf" "$image" 2>/dev/null; then
    image=$elf
  fi
  qemu_status=0
  tool_status=0
  if [ "$trace_files" -eq 1 ]; then
    trace=$work/$name.trace
    SINS_QEMU_ICOUNT=8 SINS_QEMU_LOG=$trace "$run_qemu" "$image" > "$work/$name.out" ||
      qemu_status=$?
    # shellcheck disable=SC2086  # the tool options are words
    "$tool" --begin "$begin" --end "$end" --firmware-output "$work/$name.out" \
      --symbols "$symbols" $tool_options "$trace" > "$work/$name.estimate" || tool_status=$?
  else
    fifo=$work/$name.fifo
    rm -f "$fifo"
    mkfifo "$fifo"
    # A write end held open here until qemu has finished: the reader sees the end of the trace
    # only then, and does not wait forever if qemu never opens the FIFO.
    exec 3<>"$fifo"
    # shellcheck disable=SC2086
    "$tool" --begin "$begin" --end "$end" --firmware-output "$work/$name.out" \
      --symbols "$symbols" $tool_options "$fifo" > "$work/$name.estimate" 3>&- &
    tool_pid=$!
    SINS_QEMU_ICOUNT=8 SINS_QEMU_LOG=$fifo "$run_qemu" "$image" > "$work/$name.out" 3>&- ||
      qemu_status=$?
    exec 3>&-
    wait "$tool_pid" || tool_status=$?
    rm -f "$fifo"
  fi
  rm -f "$work/$name.stripped" "$symbols"
  echo "$qemu_status $tool_status $(elapsed "$t0" "$(now)")" > "$work/$name.status"
}

start=$(now)
pids=
running=0
for elf in $elfs; do
  if [ "$jobs" -le 1 ]; then
    run_one "$elf"
    continue
  fi
  run_one "$elf" &
  pids="$pids $!"
  running=$((running + 1))
  if [ "$running" -ge "$jobs" ]; then
    first=${pids# }
    first=${first%% *}
    wait "$first" || true
    pids=${pids# }
    pids=${pids#"$first"}
    running=$((running - 1))
  fi
done
for pid in $pids; do
  wait "$pid" || true
done

status=0
model_printed=0
for elf in $elfs; do
  name=$(basename "$elf")
  read -r qemu_status tool_status seconds < "$work/$name.status"
  if [ "$model_printed" -eq 0 ] && [ -s "$work/$name.estimate" ]; then
    grep '^model ' "$work/$name.estimate" || true
    model_printed=1
  fi
  if [ -s "$work/$name.estimate" ]; then
    grep -v '^model ' "$work/$name.estimate" || true
  fi
  echo "run $name qemu_status=$qemu_status estimate_status=$tool_status seconds=$seconds"
  # The program's own status is 1 when a cycle exceeds its instruction ceiling; that is its
  # verdict, not a failure of the estimate. Anything else is.
  if [ "$qemu_status" -ne 0 ] && [ "$qemu_status" -ne 1 ]; then status=1; fi
  if [ "$tool_status" -ne 0 ]; then status=1; fi
done
echo "run all seconds=$(elapsed "$start" "$(now)")"
exit "$status"
