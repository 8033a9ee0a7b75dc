#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The firmware test: cross-build the example for a Cortex-M4F, run it under
# QEMU (mps2-an386, semihosting, -icount shift=5), compare its figures with
# the same program built for the host, check the image's symbols (no
# std::string, printf family, operator new/malloc, exception or unwinder
# symbols) and print the size, stack and instruction figures of
# docs/firmware.md.
#   bash examples/firmware/check.sh <host binary pathctl_firmware_host> <work dir>
# Exit 77 (ctest: skipped, with the reason printed) when the toolchain or
# QEMU is missing.
set -euo pipefail
host_bin="$1"
work="$2"
src="$(cd "$(dirname "$0")" && pwd)"
repo="$(cd "$src/../.." && pwd)"

for tool in arm-none-eabi-g++ arm-none-eabi-nm arm-none-eabi-size qemu-system-arm; do
  if ! command -v "$tool" >/dev/null; then
    echo "SKIPPED: $tool not found; install the Debian packages gcc-arm-none-eabi libnewlib-arm-none-eabi" \
         "libstdc++-arm-none-eabi-newlib qemu-system-arm (cmake/install-deps.sh does)"
    exit 77
  fi
done

cmake -S "$src" -B "$work" -DCMAKE_TOOLCHAIN_FILE="$repo/cmake/arm-cortex-m4f.cmake" \
  -DCMAKE_BUILD_TYPE=MinSizeRel > "$work.configure.log" 2>&1 || { cat "$work.configure.log"; exit 1; }
cmake --build "$work" -j 2

fw="$work/pathctl_fw.elf"
empty="$work/pathctl_fw_empty.elf"
qemu=(qemu-system-arm -M mps2-an386 -nographic -monitor none -serial none
      -semihosting-config enable=on,target=native -icount shift=5)
set +e
timeout 600 "${qemu[@]}" -kernel "$fw" > "$work/qemu.txt" 2>&1
qemu_status=$?
timeout 60 "${qemu[@]}" -kernel "$empty" > "$work/qemu_empty.txt" 2>&1
empty_status=$?
"$host_bin" > "$work/host.txt" 2>&1
host_status=$?
set -e
echo "--- QEMU (Cortex-M4F, float) ---"; cat "$work/qemu.txt"
echo "--- host (x86-64, float) ---"; cat "$work/host.txt"
fail=0
[[ $qemu_status == 0 ]] || { echo "FAIL: the emulated firmware exited with $qemu_status"; fail=1; }
[[ $empty_status == 0 ]] || { echo "FAIL: the empty-loop image exited with $empty_status"; fail=1; }
[[ $host_status == 0 ]] || { echo "FAIL: the host build exited with $host_status"; fail=1; }

# Agreement: the same float program on two FPUs and two libms. Tolerances:
# steps 2 %, mean error 3 mm, max error 10 mm, final position 30 mm,
# checksum 1 %; NaN and a missed goal fail on either side.
awk '
  function val(line, key,   r) { r = line; if (!match(r, " " key "=[-0-9]+")) return "x";
    r = substr(r, RSTART + length(key) + 2, RLENGTH - length(key) - 2); return r + 0 }
  function abs(v) { return v < 0 ? -v : v }
  FNR == NR && /^law=/ { split($1, a, "="); q[a[2]] = $0; next }
  /^law=/ { split($1, a, "="); h[a[2]] = $0 }
  END {
    bad = 0; n = 0
    for (law in h) {
      n++
      if (!(law in q)) { print "FAIL: " law " missing from the QEMU run"; bad = 1; continue }
      Q = q[law]; H = h[law]
      if (val(Q, "goal") != 1 || val(H, "goal") != 1) { print "FAIL: " law " missed the goal"; bad = 1 }
      if (val(Q, "nan") != 0 || val(H, "nan") != 0) { print "FAIL: " law " produced NaN"; bad = 1 }
      if (abs(val(Q, "steps") - val(H, "steps")) > 0.02 * val(H, "steps")) { print "FAIL: " law " steps differ"; bad = 1 }
      if (abs(val(Q, "mean_err_mm") - val(H, "mean_err_mm")) > 3) { print "FAIL: " law " mean error differs"; bad = 1 }
      if (abs(val(Q, "max_err_mm") - val(H, "max_err_mm")) > 10) { print "FAIL: " law " max error differs"; bad = 1 }
      if (abs(val(Q, "final_x_mm") - val(H, "final_x_mm")) > 30 || abs(val(Q, "final_y_mm") - val(H, "final_y_mm")) > 30) {
        print "FAIL: " law " final position differs"; bad = 1 }
      if (abs(val(Q, "checksum") - val(H, "checksum")) > 0.01 * abs(val(H, "checksum")) + 10) { print "FAIL: " law " checksum differs"; bad = 1 }
      printf "agreement %-22s steps %d/%d mean %d/%d mm max %d/%d mm checksum %d/%d (QEMU/host)\n", law,
        val(Q, "steps"), val(H, "steps"), val(Q, "mean_err_mm"), val(H, "mean_err_mm"),
        val(Q, "max_err_mm"), val(H, "max_err_mm"), val(Q, "checksum"), val(H, "checksum")
    }
    if (n != 2) { print "FAIL: expected 2 laws in the host output, found " n; bad = 1 }
    exit bad
  }' "$work/qemu.txt" "$work/host.txt" || fail=1

# Symbols a firmware image must not contain.
forbidden='basic_string|printf|operator new|operator delete|malloc|calloc|realloc|__cxa_|_Unwind_|__gxx_personality|__aeabi_unwind|std::__throw|_sbrk'
if arm-none-eabi-nm -C "$fw" | grep -E "$forbidden"; then
  echo "FAIL: the firmware image links the symbols above"
  fail=1
else
  echo "symbols: none of /$forbidden/ in pathctl_fw.elf"
fi

# Figures.
read -r text data bss _ < <(arm-none-eabi-size "$fw" | tail -1)
read -r etext edata ebss _ < <(arm-none-eabi-size "$empty" | tail -1)
path_hex=$(arm-none-eabi-nm -S -C "$fw" | awk '$4 == "fw::g_path" { print $2 }')
path_bytes=$((16#${path_hex:-0}))
echo "size pathctl_fw.elf: text $text data $data bss $bss bytes"
echo "size pathctl_fw_empty.elf: text $etext data $edata bss $ebss bytes"
echo "size added by the control code: flash $((text + data - etext - edata)) bytes," \
     "RAM $((data + bss - edata - ebss)) bytes of which path storage $path_bytes bytes," \
     "RAM besides the path $((data + bss - edata - ebss - path_bytes)) bytes"
echo "stack-usage: largest frames of pathctl functions (-fstack-usage, static):"
# (awk, not head: an early-closed pipe would fail under pipefail)
sort -t$'\t' -k2 -n -r "$work"/CMakeFiles/pathctl_fw.dir/arm/*.su | awk 'NR <= 6' |
  sed -E 's/^[^\t]*:[0-9]+:[0-9]+:([^(\t]*)[^\t]*\t([0-9]+)\t.*$/  \2 bytes  \1/'
grep '^stack ' "$work/qemu.txt" | sed 's/^/measured /'

# Targets of docs/firmware.md (instruction counts are deterministic under
# -icount: QEMU counts guest instructions, not cycles).
hbz_mean=$(awk '/^law=hbz_skid_steer/ { for (i = 1; i <= NF; i++) if ($i ~ /^insn_mean=/) { sub("insn_mean=", "", $i); print $i } }' "$work/qemu.txt")
echo "instructions per Hbz step (mean): ${hbz_mean:-?}"
((${hbz_mean:-99999} <= 10000)) || { echo "FAIL: a Hbz step takes more than 10,000 instructions on average"; fail=1; }
added_flash=$((text + data - etext - edata))
added_ram=$((data + bss - edata - ebss - path_bytes))
((added_flash <= 32768)) || { echo "FAIL: the control code adds more than 32 KiB of flash"; fail=1; }
((added_ram <= 8192)) || { echo "FAIL: the control code adds more than 8 KiB of RAM besides the path"; fail=1; }
exit $fail
