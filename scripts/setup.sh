#!/usr/bin/env bash
# Installs every Debian 12 package lightnav needs to build, test and benchmark.
# Safe to run again: apt-get skips what is already there. Needs root (or sudo).
set -euo pipefail
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
PACKAGES=(
  build-essential cmake ninja-build pkg-config git
  libmrpt-dev mrpt-apps mrpt-common            # MRPT 2.5 libraries, rawlog-edit, sample data
  libeigen3-dev libopencv-dev libbox2d-dev
  libdeflate-dev zlib1g-dev                    # vslam: PNG inflate for TUM frames; CRC-32 of atlas files
  coinor-libipopt-dev                          # Ipopt 3.11 (MUMPS)
  libgtest-dev libgmock-dev libbenchmark-dev
  clang libclang-rt-14-dev llvm libjpeg-dev    # scripts/fuzz.sh: clang 14, libFuzzer + sanitizer runtimes
                                               # (only Recommended by clang-14), llvm-symbolizer;
                                               # jpeglib.h for tests/fuzz/jpeg_error_handler.cpp
  chromium chromium-driver                     # tests/report: report.html rendered headless (--dump-dom)
)
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${PACKAGES[@]}" >/dev/null
echo "setup: installed ${#PACKAGES[@]} packages"
