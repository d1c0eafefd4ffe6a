#!/usr/bin/env bash
# Checks that a change of code changes no result: runs the same closed-loop runs with two lightnav
# binaries and compares their outputs byte for byte (trajectory.csv, plan.csv, tracker.txt; the
# wall-clock fields of metrics.json are the only ones allowed to differ, and are not compared).
#   scripts/compare_runs.sh OLD_LIGHTNAV NEW_LIGHTNAV [OUT_DIR]      (default OUT_DIR: build/compare)
# e.g. build the parent commit into build-old/, then: scripts/compare_runs.sh build-old/apps/lightnav/lightnav build/apps/lightnav/lightnav
# The runs: the paper room t0..t3 with true localisation (the planner's controller and the TEB) and
# with the camera tracker, and paper_room_unmapped t1 with the tracker and the TEB. Exit 0: identical.
set -euo pipefail
cd "$(dirname "$0")/.."
[ $# -ge 2 ] || { echo "usage: scripts/compare_runs.sh OLD_LIGHTNAV NEW_LIGHTNAV [OUT_DIR]" >&2; exit 2; }
old="$1" new="$2" out="${3:-build/compare}"
for b in "$old" "$new"; do [ -x "$b" ] || { echo "compare_runs: $b is not an executable" >&2; exit 2; }; done
runs=()
for t in t0 t1 t2 t3; do
  runs+=("truth_$t|scenarios/paper_room.ini --target $t --localization truth --local-planner none")
  runs+=("teb_$t|scenarios/paper_room.ini --target $t --localization truth --local-planner teb")
  runs+=("vslam_$t|scenarios/paper_room.ini --target $t --localization vslam --local-planner none")
done
runs+=("unmapped_vslam_t1|scenarios/paper_room_unmapped.ini --target t1 --localization vslam --local-planner teb")
rm -rf "$out"
differ=0
for r in "${runs[@]}"; do
  name="${r%%|*}" args="${r#*|}"
  for side in old new; do
    bin="$old"; [ "$side" = new ] && bin="$new"
    # exit 3 (goal not reached) is a result like any other
    "$bin" run $args --out "$out/$side/$name" >/dev/null 2>&1 || [ $? -eq 3 ] || { echo "compare_runs: $side failed on $name" >&2; exit 1; }
  done
  for f in trajectory.csv plan.csv tracker.txt; do
    [ -f "$out/old/$name/$f" ] || [ -f "$out/new/$name/$f" ] || continue
    if ! cmp -s "$out/old/$name/$f" "$out/new/$name/$f"; then echo "DIFFERS: $name/$f"; differ=1; fi
  done
done
[ $differ -eq 0 ] && echo "compare_runs: ${#runs[@]} runs, every output identical"
exit $differ
