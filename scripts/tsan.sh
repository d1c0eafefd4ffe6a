#!/usr/bin/env bash
# ThreadSanitizer over the tracker's threaded code: builds build-tsan/ (RelWithDebInfo,
# -fsanitize=thread; only the targets below) and runs the frame pipeline's tests, the tracker's
# (frames prepared on other threads among them, and the real TUM frames read and decoded on the
# pipeline's thread when ../shared/data is there), and the loop's tracking thread (LocalizedRobot: a
# drive tracked on the worker against the control thread). Exits non-zero at a data race, a failed test or a
# build error. Loop closing runs on the tracking thread (no thread of its own yet), so its tests add
# nothing here but time (their rendered drives take minutes under TSan): --loop adds them.
#   scripts/tsan.sh          the library tests (no lightnav binary)
#   scripts/tsan.sh --loop   also the loop-closing tests
#   scripts/tsan.sh --cli    also lightnav and `lightnav track` end to end (test_vslam_track_cli:
#                            --threads 2 against 1, a damaged PNG on the pipeline's thread); builds
#                            every module, several times longer
set -euo pipefail
cd "$(dirname "$0")/.."
cli=false
loop=false
for a in "$@"; do
  case "$a" in
    --cli) cli=true ;;
    --loop) loop=true ;;
    *) echo "tsan: unknown argument '$a' (expected --cli or --loop)" >&2; exit 2 ;;
  esac
done
dir=build-tsan
targets=(test_vslam_frame_pipeline test_vslam_tracker test_nav)
# (LocalizedRobot's other tests track on one thread: nothing for TSan to see there.)
tests='FramePipeline|Tracker|LocalizedRobot.TheWorkerThread'
if $loop; then
  targets+=(test_vslam_loop_closing)
  tests="$tests|test_vslam_loop_closing"
fi
if $cli; then
  targets+=(lightnav test_vslam_track_cli)
  tests="$tests|TrackCli"
fi
launcher=()
command -v ccache >/dev/null 2>&1 && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
LIGHTNAV_BUILD_TARGETS="${targets[*]}" bash scripts/build.sh "$dir" "${launcher[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS="-fsanitize=thread -fno-omit-frame-pointer" -DCMAKE_EXE_LINKER_FLAGS=-fsanitize=thread \
  -DLIGHTNAV_BUILD_TESTS=ON -DLIGHTNAV_BUILD_BENCH=OFF
# halt_on_error: the first race fails its test (and a lightnav run under the CLI tests exits 66,
# which those tests see as a wrong exit code).
export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:${TSAN_OPTIONS:-}"
(cd "$dir" && ctest --output-on-failure -j2 -R "$tests")
