#!/usr/bin/env bash
# The firmware's budgets on QEMU's netduinoplus2 (STM32F405, Cortex-M4F at
# 168 MHz), in f32 with the default options: instructions and stack per
# measured region, and flash. Prints a Markdown table (benches/README.md).
# Usage: tests/firmware/measure/run.sh   (needs qemu-system-arm and gcc)
#
# Instructions: the regions.c plugin counts every guest instruction and
# notes the count at each run of `kinematics_mark`, which the firmware runs
# as each region begins and ends. Stack: the depth the stack reached during
# the region, from the stack painted before it (the firmware prints it).
# Flash: text + data of the 3-RPR alone and of both, at opt-level "s".
# Time: instructions × CPI / 168 MHz with CPI = 1.25, an assumption (most
# Cortex-M4 instructions take one cycle, loads and taken branches two or
# three, divisions and square roots 14, and flash wait states are mostly
# hidden by the STM32F4's prefetch and cache); QEMU counts, it does not time.
set -euo pipefail
cd "$(dirname "$0")/.."
target=thumbv7em-none-eabihf
work=target/measure
mkdir -p "$work"
gcc -O2 -shared -fPIC -Wall -Wextra -o "$work/libregions.so" measure/regions.c
cargo build -q --release --features board --target $target
elf=target/$target/release/firmware
mark=$(nm "$elf" | awk '/ kinematics_mark$/ { print $1 }')
mark=$(printf '0x%x' $((0x$mark & ~1)))
timeout 900 qemu-system-arm -cpu cortex-m4 -machine netduinoplus2 -nographic \
    -semihosting-config enable=on,target=native \
    -plugin "$work/libregions.so,mark=$mark" -d plugin \
    -kernel "$elf" >"$work/run.out" 2>&1
flash() {
    cargo build -q --profile size --features "board $1" --target $target
    size -A "target/$target/size/firmware" |
        awk '$1 == ".vector_table" || $1 == ".text" || $1 == ".rodata" || $1 == ".data" { s += $2 } END { print s }'
}
both=$(flash "")
alone=$(flash three-rpr-only)
awk -v both="$both" -v alone="$alone" '
    /^region: / { sub(/^region: /, ""); names[++n] = $0 }
    /^stack: / { stack[++s] = $2 }
    /^regions: [0-9]+$/ { marks[++m] = $2 }
    END {
        print "| region | instructions | µs at 168 MHz (CPI 1.25) | stack, bytes |"
        print "|---|---|---|---|"
        for (i = 1; i <= n; i++) {
            count = marks[2 * i] - marks[2 * i - 1]
            printf "| %s | %d | %.1f | %d |\n", names[i], count, count * 1.25 / 168, stack[i]
        }
        printf "\nFlash (text, read-only data, vector table, opt-level \"s\"): 3-RPR alone %.1f KB, both %.1f KB.\n", alone / 1024, both / 1024
    }' "$work/run.out"
