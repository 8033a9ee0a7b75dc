#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Install the Debian packages pathctl's build, tests, benchmarks and demo need,
# skipping those already present. Used by tests/run_all.sh and
# examples/run_demo.sh; safe to run repeatedly.
set -euo pipefail

packages=(cmake g++ make ninja-build libeigen3-dev catch2 libbenchmark-dev doxygen)
# The tuner component (pathctl::tune): NLopt.
packages+=(libnlopt-cxx-dev)
# The physics plant component (pathctl::mujoco): MuJoCo.
packages+=(libmujoco-dev)
# The Python bindings: pybind11 and Debian's python3 with numpy; pytest and
# matplotlib for their tests and examples.
packages+=(pybind11-dev python3-dev python3-numpy python3-pytest python3-matplotlib)
# The firmware test: the Cortex-M4F cross toolchain with newlib and QEMU.
packages+=(gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib qemu-system-arm)
if [[ "${PATHCTL_WITH_CLANG:-0}" == 1 ]]; then
  packages+=(clang libclang-rt-dev)
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if ((${#missing[@]} == 0)); then
  exit 0
fi

echo "pathctl: installing missing Debian packages: ${missing[*]}"
sudo_cmd=()
if [[ "$(id -u)" != 0 ]]; then
  sudo_cmd=(sudo)
fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
