#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz/) in build-fuzz/ with clang, -DLIGHTNAV_FUZZ=ON
# (-fsanitize=fuzzer,address,undefined; only the reader modules) and runs each for SECONDS
# (default 60) on its committed seeds (tests/fuzz/corpus/<target>/, read only) plus a working
# corpus in build-fuzz/corpus/<target>/ that grows from run to run. Exits non-zero at the first
# crash, sanitizer report, leak, uncaught non-lightnav::Error exception or slow input (> 10 s);
# the input is saved as build-fuzz/artifacts/<target>/crash-* (or leak-, timeout-, oom-) and can
# be replayed with: build-fuzz/tests/fuzz/fuzz_<target> FILE
#   scripts/fuzz.sh [SECONDS] [TARGET...]        (targets: scenario tum rawlog atlas grid; default all)
# libFuzzer's random seed is fixed, FUZZ_SEED (default 1), and the targets run without address-space
# randomisation where setarch -R is allowed, so that a run from a fresh clone (an empty working
# corpus) mutates the same inputs: the same commit fuzzes the same inputs, up to how many fit in
# SECONDS (a working corpus left by earlier runs changes them too). FUZZ_SEED=N scripts/fuzz.sh ...
# tries other inputs, FUZZ_SEED=0 lets libFuzzer pick one; the log names the seed used ("Seed: N"),
# so a run that found something can be repeated from the same corpus.
# Long runs, docs/RELIABILITY.md: scripts/fuzz.sh 3600 rawlog, or the binary with -jobs=N.
set -euo pipefail
cd "$(dirname "$0")/.."
secs="${1:-60}"
seed="${FUZZ_SEED:-1}"
[[ "$seed" =~ ^[0-9]+$ ]] || { echo "fuzz: FUZZ_SEED must be a number, got '$seed'" >&2; exit 2; }
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(scenario tum rawlog atlas grid)
dir=build-fuzz
gen=()
command -v ninja >/dev/null 2>&1 && gen=(-G Ninja)
cmake -S . -B "$dir" "${gen[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DLIGHTNAV_FUZZ=ON >/dev/null
cmake --build "$dir" -j"$(nproc)" --target "${targets[@]/#/fuzz_}"
# Some instrumented branches depend on where the heap puts a block, and AddressSanitizer's heap moves
# with ASLR: the initial coverage of fuzz_rawlog differed by an edge or two from run to run, and the
# inputs after it diverged; without ASLR two runs with one seed kept the same inputs and corpus.
norand=()
if setarch "$(uname -m)" -R true >/dev/null 2>&1; then
  norand=(setarch "$(uname -m)" -R)
else
  echo "fuzz: setarch -R is not allowed here: address-space randomisation stays on, runs may differ" >&2
fi
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:${ASAN_OPTIONS:-}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:${UBSAN_OPTIONS:-}"
for t in "${targets[@]}"; do
  mkdir -p "$dir/corpus/$t" "$dir/artifacts/$t" "$dir/logs"
  log="$dir/logs/$t.log"
  echo "== fuzz_$t for ${secs} s, seed $seed (log: $log)"
  # -rss_limit_mb: AddressSanitizer keeps freed memory (quarantine, caches); fuzz_rawlog's budget
  # (tests/fuzz/allocation_cap.cpp) allows each input 1 GiB live, so its resident size reaches about 1.9 GB.
  if ! "${norand[@]}" "$dir/tests/fuzz/fuzz_$t" -seed="$seed" -max_total_time="$secs" -timeout=10 -rss_limit_mb=3072 -print_final_stats=1 \
       -artifact_prefix="$dir/artifacts/$t/" "$dir/corpus/$t" "tests/fuzz/corpus/$t" >"$log" 2>&1; then
    tail -n 60 "$log"
    echo "fuzz: fuzz_$t FAILED: see $log and $dir/artifacts/$t/" >&2
    exit 1
  fi
  grep -E "^(stat::number_of_executed_units|stat::peak_rss_mb)|^#[0-9]+ +DONE" "$log" | tr '\n' ' '
  echo
done
