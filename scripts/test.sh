#!/usr/bin/env bash
# The whole test suite on a fresh Debian 12 machine: installs the dependencies, builds and runs every
# test, then builds again with AddressSanitizer + UndefinedBehaviorSanitizer (build-asan/) and runs
# the suite there too. Tests that need ../shared/data skip with a message when it is absent. Between
# the two, the installed package is checked with docs/examples/find_package_planning; after them the
# threaded tracker's tests run under ThreadSanitizer (scripts/tsan.sh, build-tsan/); under CI
# (CI=true) each fuzz target runs 60 s at the end (scripts/fuzz.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
echo "== release build and tests"
bash scripts/build.sh build -DLIGHTNAV_BUILD_TESTS=ON -DLIGHTNAV_BUILD_BENCH=ON
(cd build && ctest --output-on-failure -j"$(nproc)")
echo "== installed package: docs/examples/find_package_planning built against cmake --install build"
rm -rf build/install-test build/example
cmake --install build --prefix "$PWD/build/install-test" >/dev/null
cmake -S docs/examples/find_package_planning -B build/example -DCMAKE_PREFIX_PATH="$PWD/build/install-test" >/dev/null
cmake --build build/example -j"$(nproc)"
build/example/plan_paper_room scenarios/paper_room.ini
echo "== sanitizer build (address, undefined) and tests"
bash scripts/build.sh build-asan -DLIGHTNAV_SANITIZE=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DLIGHTNAV_BUILD_TESTS=ON -DLIGHTNAV_BUILD_BENCH=OFF
(cd build-asan && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --output-on-failure -j"$(nproc)")
echo "== thread sanitizer build (build-tsan/) and the threaded tracker's tests"
bash scripts/tsan.sh
if [ "${CI:-}" = true ]; then
  echo "== fuzzing smoke (libFuzzer, 60 s per target, build-fuzz/)"
  bash scripts/fuzz.sh 60
fi
