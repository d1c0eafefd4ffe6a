#!/usr/bin/env bash
# Configures and builds lightnav into a build directory.
#   scripts/build.sh [BUILD_DIR] [extra cmake args...]     (default BUILD_DIR: build)
# LIGHTNAV_BUILD_TARGETS="a b ...": build only those targets (default: all).
set -euo pipefail
cd "$(dirname "$0")/.."
dir="${1:-build}"
shift || true
gen=()
command -v ninja >/dev/null 2>&1 && gen=(-G Ninja)
cmake -S . -B "$dir" "${gen[@]}" -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
targets=()
[[ -n ${LIGHTNAV_BUILD_TARGETS:-} ]] && targets=(--target $LIGHTNAV_BUILD_TARGETS)
cmake --build "$dir" -j"$(nproc)" "${targets[@]}"
