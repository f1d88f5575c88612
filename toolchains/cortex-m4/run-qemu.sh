#!/bin/sh
# Runs a bare-metal Cortex-M4F program on qemu-system-arm's MPS2 AN386 model:
#   run-qemu.sh ELF [ARGS...]
# The program gets ELF ARGS... as its semihosting command line (start-up code splits it at spaces,
# so an argument cannot contain a space), reads and writes the host's files and standard streams
# through semihosting, and its exit status becomes this script's. A program still running after
# SINS_QEMU_TIMEOUT seconds (default 900) is stopped and the status is 124.
set -eu

if [ "$#" -lt 1 ]; then
  echo "usage: run-qemu.sh ELF [ARGS...]" >&2
  exit 2
fi
elf=$1

# -semihosting-config is a comma-separated option list: a comma inside a value is written twice.
config="enable=on,target=native"
for arg in "$@"; do
  case $arg in
    *" "*)
      echo "run-qemu.sh: argument contains a space, which the command line cannot carry: $arg" >&2
      exit 2
      ;;
  esac
  config="$config,arg=$(printf '%s' "$arg" | sed 's/,/,,/g')"
done

exec timeout --kill-after=10 "${SINS_QEMU_TIMEOUT:-900}" \
  qemu-system-arm -M mps2-an386 -nographic -monitor none -serial none \
  -semihosting-config "$config" -kernel "$elf"
