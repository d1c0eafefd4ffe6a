#!/usr/bin/env bash
# Reruns every experiment whose figures docs/RESULTS.md and docs/PERFORMANCE.md state in tables and
# rewrites those tables in place, between their markers
#   <!-- results:NAME begin --> ... <!-- results:NAME end -->
# so each figure in them comes from this one command (the command of each experiment is shown above
# its table in the docs). History lives in git, not in the docs.
#
#   bash scripts/results.sh          quick (about 10 minutes on 2 cores): the paper-room comparison,
#                                    the camera-tracker runs, the TEB runs on the quadrant atlas, the
#                                    TUM tracking, and the micro benchmarks at short min_time
#   bash scripts/results.sh --full   adds the long sweeps: 200 random rooms, the scaling study, the
#                                    whole-room mapping drive (loop closing on and off) with the TEB
#                                    runs and the relocalisation benchmark on its atlas, all TEB cycle
#                                    variants, and the benchmarks' full repetitions
#
# Outputs of the experiments land in build/results/ (RESULTS_DIR); tables a mode does not run keep
# their previous text. Builds build/ with the benchmarks first if a program is missing.
# The real TUM sequences are read from ../shared/data beside the repository, or LIGHTNAV_DATA=DIR
# (a folder holding tum_fr1_rpy_head120/ and tum_fr3_cabinet_kf58/); without them the tables that
# need them keep their text, and the script says so.
set -euo pipefail
cd "$(dirname "$0")/.."

full=0
for a in "$@"; do
  case "$a" in
    --full) full=1 ;;
    -h|--help) sed -n 2,17p "$0"; exit 0 ;;
    *) echo "results.sh: unknown option $a (expected --full)" >&2; exit 2 ;;
  esac
done

L=build/apps/lightnav/lightnav
B=build/bench
if [[ ! -x $L || ! -x $B/planning/bench_planning || ! -x $B/local/bench_teb ]]; then
  bash scripts/build.sh build -DLIGHTNAV_BUILD_BENCH=ON
fi

out="${RESULTS_DIR:-build/results}"
rm -rf "$out"
mkdir -p "$out/tables"
tables="$out/tables"
py() { python3 scripts/results_tables.py "$@"; }
step() { echo "results.sh: $(date +%T) $*" >&2; }
data="${LIGHTNAV_DATA:-../shared/data}"
fr1="$data/tum_fr1_rpy_head120" fr3="$data/tum_fr3_cabinet_kf58"
have_tum=0
[[ -d $fr1 && -d $fr3 ]] && have_tum=1
((have_tum)) || step "no TUM data in $data (set LIGHTNAV_DATA=DIR): the tracker's TUM tables keep their text"
started=$(date +%s)

if ((full)); then
  reps=(--benchmark_repetitions=10 --benchmark_report_aggregates_only=true)
  reps5=(--benchmark_repetitions=5 --benchmark_report_aggregates_only=true)
else
  reps=(--benchmark_repetitions=3 --benchmark_report_aggregates_only=true --benchmark_min_time=0.05)
  reps5=("${reps[@]}")
fi
gb() {  # gb NAME PROGRAM ARGS...: a Google Benchmark program's JSON into $out/NAME.json
  local name=$1; shift
  step "benchmark $name"
  "$@" --benchmark_format=json --benchmark_out_format=json --benchmark_out="$out/$name.json" >"$out/$name.log" 2>&1
}

# --- docs/RESULTS.md ------------------------------------------------------------------------------

step "paper room: cbf, apf, voronoi x t0..t3 x 10"
$L bench scenarios/paper_room.ini --planners cbf,apf,voronoi --targets all --repeat 10 --out "$out/study_paper" 2>"$out/study_paper.log"
py table "$tables/paper-planners.md" bench-planners "$out/study_paper/bench.md"
py table "$tables/paper-targets.md" bench-targets "$out/study_paper/bench.md"

if ((full)); then
  step "200 random rooms"
  $L bench --random 200 --seed 1 --tables 9 --planners cbf,apf,voronoi --out "$out/study_random" 2>"$out/study_random.log"
  py table "$tables/random-rooms.md" bench-planners "$out/study_random/bench.md"
  $L bench --random 200 --seed 1 --tables 9 --planners cbf --set planner.cbf.guide=none --out "$out/study_random_noguide" 2>"$out/study_random_noguide.log"
  py table "$tables/random-rooms-noguide.md" bench-planners "$out/study_random_noguide/bench.md"
  $L bench --random 100 --seed 202 --tables 16 --density 0.13 --planners cbf --out "$out/study_random_dense" 2>"$out/study_random_dense.log"
  py table "$tables/random-rooms-dense.md" bench-planners "$out/study_random_dense/bench.md"

  step "1,000 random rooms held out from tuning (500 sparse, 500 dense) and tight rooms without a path"
  $L bench --random 500 --seed 31000 --tables 9 --planners cbf --out "$out/study_heldout_sparse" 2>"$out/study_heldout_sparse.log"
  py table "$tables/heldout-sparse.md" bench-planners "$out/study_heldout_sparse/bench.md"
  $L bench --random 500 --seed 32000 --tables 16 --density 0.13 --planners cbf --out "$out/study_heldout_dense" 2>"$out/study_heldout_dense.log"
  py table "$tables/heldout-dense.md" bench-planners "$out/study_heldout_dense/bench.md"
  $L bench --random 200 --seed 33000 --tables 16 --density 0.13 --planners cbf --set car.safe_radius=0.5 \
    --out "$out/study_tight" 2>"$out/study_tight.log"
  py table "$tables/tight-rooms.md" no-path "$out/study_tight/bench.csv"

  step "scaling study"
  $B/scaling/scaling_study --rooms 5 --png "$out/scaling.png" >"$out/scaling.txt"
  py table "$tables/scaling.md" scaling "$out/scaling.txt"
fi

if ((have_tum)); then
  step "tracker on the TUM folders, culling on (seeds 1-8) and off"
  for s in 1 2 3 4 5 6 7 8; do
    $L track --tum "$fr1" --seed $s --out "$out/track/fr1-on-$s" 2>>"$out/track.log"
  done
  $L track --tum "$fr1" --no-epipolar-culling --out "$out/track/fr1-off-1" 2>>"$out/track.log"
  $L track --tum "$fr3" --out "$out/track/fr3-on-1" 2>>"$out/track.log"
  $L track --tum "$fr3" --no-epipolar-culling --out "$out/track/fr3-off-1" 2>>"$out/track.log"

  step "rendered drives recorded by run --record, tracked with and without culling"
  mover="$out/paper_room_mover.ini"
  { cat scenarios/paper_room.ini; printf '\n[obstacle.mover]\nshape = box\nsize = 0.4 0.4 0.8\nmapped = false\npath = 1.5 -4.6 1.5 -3.4\nspeed = 0.4\n'; } >"$mover"
  $L run scenarios/paper_room.ini --target t1 --local-planner none --record --out "$out/rec-static" 2>>"$out/track.log"
  $L run "$mover" --target t1 --local-planner none --record --out "$out/rec-mover" 2>>"$out/track.log" || true
  for r in static mover; do
    for s in 1 2 3; do
      $L track --rawlog "$out/rec-$r/run.rawlog" --seed $s --out "$out/track/rec-$r-on-$s" 2>>"$out/track.log"
    done
    $L track --rawlog "$out/rec-$r/run.rawlog" --no-epipolar-culling --out "$out/track/rec-$r-off-1" 2>>"$out/track.log"
    rm -f "$out/rec-$r/run.rawlog"  # about 0.4 GB each
  done
  py table "$tables/track-culling.md" track \
    "TUM fr1_rpy_head120 (real Kinect)=$out/track/fr1-on-*" "TUM fr1_rpy_head120 (real Kinect)=$out/track/fr1-off-*" \
    "TUM fr3_cabinet_kf58 (real, keyframes 0.67 s apart)=$out/track/fr3-on-*" "TUM fr3_cabinet_kf58 (real, keyframes 0.67 s apart)=$out/track/fr3-off-*" \
    "paper room t1 drive (run --record, noise on)=$out/track/rec-static-on-*" "paper room t1 drive (run --record, noise on)=$out/track/rec-static-off-*" \
    "the same with a box shuttling across the view=$out/track/rec-mover-on-*" "the same with a box shuttling across the view=$out/track/rec-mover-off-*"
fi

step "true localisation: t0..t3"
$L run scenarios/paper_room.ini --target all --out "$out/truth" >"$out/truth.txt" 2>"$out/truth.log"
py table "$tables/truth-loop.md" truth-loop "$out/truth/*"

step "TEB with true localisation, t1, LDL' and MUMPS"
$L run scenarios/paper_room.ini --target t1 --local-planner teb --out "$out/teb-truth-ldl" 2>"$out/teb-truth.log" || true
$L run scenarios/paper_room.ini --target t1 --local-planner teb --set teb.linear_solver=mumps --out "$out/teb-truth-mumps" 2>>"$out/teb-truth.log" || true
py table "$tables/teb-truth.md" teb-truth "truth, lightnav's LDL' (default)=$out/teb-truth-ldl" "truth, MUMPS=$out/teb-truth-mumps"

step "camera tracker in the loop: t0..t3 x seeds 1-3"
for t in t0 t1 t2 t3; do
  for s in 1 2 3; do
    $L run scenarios/paper_room.ini --target $t --seed $s --localization vslam --local-planner none \
      --out "$out/vslam/$t-seed$s" 2>>"$out/vslam.log" || true
  done
done
py table "$tables/vslam-loop.md" vslam-loop "$out/vslam/*"

step "vslam + TEB, t0..t3: one thread against the default (one per core), twice each, interleaved"
for rep in 1 2; do
  for t in t0 t1 t2 t3; do
    for n in 1 0; do
      $L run scenarios/paper_room.ini --target $t --localization vslam --local-planner teb --threads $n \
        --out "$out/loop-threads/$t-threads$n-$rep" 2>>"$out/loop-threads.log" || true
    done
  done
done
py table "$tables/loop-threads.md" loop-threads "$out/loop-threads"

step "quadrant atlas, then TEB on the camera's pose"
# a quarter of the room: an incomplete map (exit 3) that the TEB runs below relocalise and plan in
$L map scenarios/paper_room.ini --set "mapping.route=-1.5 -4.25 -1.5 -1.5 -4.25 -1.5" --out "$out/atlas-quadrant" \
  2>"$out/atlas-quadrant.log" || [ $? -eq 3 ]
teb_runs() {  # teb_runs ATLAS OUTDIR
  local k=0
  for t in t0 t1 t2 t3; do
    $L run scenarios/paper_room.ini --target $t --atlas "$1" --localization vslam --local-planner teb \
      --out "$2/$k-paper_room-$t" 2>>"$2.log" || true
    k=$((k + 1))
  done
  for sc in paper_room_unmapped paper_room_moving; do
    $L run scenarios/$sc.ini --target t1 --atlas "$1" --localization vslam --local-planner teb \
      --out "$2/$k-$sc-t1" 2>>"$2.log" || true
    k=$((k + 1))
  done
}
teb_runs "$out/atlas-quadrant" "$out/teb-quadrant"
py table "$tables/teb-quadrant.md" teb-loop "$out/teb-quadrant/*"
py table "$tables/atlas-quadrant.md" mapping "quadrant route=$out/atlas-quadrant"

if ((full)); then
  step "whole-room mapping drive: exploring (default), loop closing off, the fixed route"
  /usr/bin/time -v $L map scenarios/paper_room.ini --out "$out/atlas-room" 2>"$out/atlas-room.log"
  $L map scenarios/paper_room.ini --set vslam.loop_closing=false --out "$out/atlas-room-noloop" 2>"$out/atlas-room-noloop.log" || true
  $L map scenarios/paper_room.ini --set mapping.strategy=route --out "$out/atlas-room-route" 2>"$out/atlas-room-route.log" || true
  py table "$tables/mapping-room.md" mapping "exploring, loop closing on (default)=$out/atlas-room" \
    "exploring, loop closing off=$out/atlas-room-noloop" "the fixed route (strategy = route)=$out/atlas-room-route"
  grep -E "Maximum resident|Elapsed" "$out/atlas-room.log" >"$out/atlas-room-time.txt" || true

  step "exploring random rooms held out from tuning (seed 9000)"
  $L generate --random 8 --seed 9000 --out "$out/explore-rooms" >/dev/null
  for f in "$out"/explore-rooms/random_9000_*.ini; do
    $L map "$f" --out "$out/explore-rooms/$(basename "$f" .ini)-map" 2>>"$out/explore-rooms.log" || true
  done
  py table "$tables/explore-rooms.md" explore-rooms "$out/explore-rooms/*-map"

  step "the whole camera-only system on random rooms held out from tuning (seed 39000): map, relocalise, drive"
  $L bench --random 8 --seed 39000 --tables 9 --pipeline full --starts 2 --out "$out/pipeline-rooms" 2>"$out/pipeline-rooms.log"
  py table "$tables/pipeline-rooms.md" bench-pipeline "$out/pipeline-rooms/bench.md"

  step "TEB on the camera's pose in the whole-room atlas"
  teb_runs "$out/atlas-room" "$out/teb-room"
  py table "$tables/teb-room.md" teb-loop "$out/teb-room/*"

  LIGHTNAV_ATLAS_CACHE="$out/atlas-room" gb reloc $B/vslam/bench_reloc --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
  py table "$tables/reloc-bench.md" reloc-bench "$out/reloc.json"
  step "relocalisation with the turn search"
  $B/vslam/reloc_study "$out/atlas-room" turn_step=1 >"$out/reloc_study-7.txt" 2>&1
  $B/vslam/reloc_study "$out/atlas-room" turn_step=1 seed=11 >"$out/reloc_study-11.txt" 2>&1
  py table "$tables/reloc-study.md" reloc-study "100 random free poses, seed 7 (default)=$out/reloc_study-7.txt" \
    "another 100, seed 11=$out/reloc_study-11.txt"

  step "TEB on 200 of the held-out sparse rooms, truth and vslam (the scenario's map)"
  for loc in truth vslam; do
    $L bench --random 200 --seed 31000 --tables 9 --planners cbf --set run.local_planner=teb --set run.localization=$loc \
      --out "$out/teb-rooms-$loc" 2>"$out/teb-rooms-$loc.log"
    py table "$tables/teb-rooms-$loc.md" bench-planners "$out/teb-rooms-$loc/bench.md"
  done
  $L bench --random 200 --seed 34000 --tables 9 --planners cbf --set run.local_planner=teb --set run.localization=truth \
    --out "$out/teb-rooms-truth-34000" 2>"$out/teb-rooms-truth-34000.log"
  py table "$tables/teb-rooms-truth-34000.md" bench-planners "$out/teb-rooms-truth-34000/bench.md"

  step "a wrong belief: 50 held-out rooms with a wrong map, 50 with a wrong start pose (vslam + TEB)"
  $L bench --random 50 --seed 36000 --tables 9 --planners cbf --set run.local_planner=teb --set run.localization=vslam \
    --set faults.map_shift=0.5 --set faults.map_drop=1 --out "$out/wrong-map" 2>"$out/wrong-map.log"
  $L bench --random 50 --seed 36000 --tables 9 --planners cbf --set run.local_planner=teb --set run.localization=vslam \
    --set faults.pose_offset=0.5 --out "$out/pose-offset" 2>"$out/pose-offset.log"
  py table "$tables/wrong-belief.md" wrong-belief "one obstacle 0.5 m off, one left out (map_shift = 0.5, map_drop = 1)=$out/wrong-map/bench.csv" \
    "the start 0.5 m off (pose_offset = 0.5)=$out/pose-offset/bench.csv"

  step "moving obstacles: three scenarios x seven mover speeds x three seeds, TEB, truth and vslam"
  for loc in truth vslam; do
    $L bench scenarios/paper_room_{side,crossing,walkers}.ini --planners cbf --targets t2 \
      --sweep obstacle.mover.speed=0.1,0.2,0.3,0.5,0.8,1.1,1.5 --sweep scenario.seed=1,2,3 \
      --set run.localization=$loc --out "$out/movers-$loc" 2>>"$out/movers.log"
    py table "$tables/movers-$loc.md" movers "$out/movers-$loc/bench.csv"
  done
fi

# --- docs/PERFORMANCE.md --------------------------------------------------------------------------

gb planning $B/planning/bench_planning "${reps[@]}"
gb baselines $B/planning/bench_baselines "${reps[@]}"
py table "$tables/planning-bench.md" planning "$out/planning.json" "$out/baselines.json"

gb render $B/render/bench_render --benchmark_filter='_Noise/|Exact|SceneBuild' "${reps[@]}"
py table "$tables/render-bench.md" render "$out/render.json"

gb vslam $B/vslam/bench_vslam --benchmark_enable_random_interleaving=true "${reps5[@]}"
py table "$tables/tracker-bench.md" tracker "$out/vslam.json"

step "lightnav track --tum, the whole command, with 1, 2 and 3 threads (3 runs each, interleaved)"
tum="$fr1"
if ((have_tum)); then
  : >"$out/track-threads.txt"
  for rep in 1 2 3; do
    for n in 1 2 3; do
      /usr/bin/time -f "$n %e" -a -o "$out/track-threads.txt" $L track --tum $tum --threads $n --out "$out/track-threads-$n" 2>/dev/null
    done
  done
  py table "$tables/track-command.md" track-command "$out/track-threads-1/metrics.json" "$out/track-threads.txt"
fi

gb mapping $B/mapping/bench_mapping "${reps5[@]}"
py table "$tables/mapping-bench.md" mapping-bench "$out/mapping.json"

if ((full)); then
  gb teb $B/local/bench_teb --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
else
  gb teb $B/local/bench_teb --benchmark_filter='exact_hessian_ldl|Courses'
fi
py table "$tables/teb-bench.md" teb-bench 'exact_hessian_ldl|Courses' "$out/teb.json"
((full)) && py table "$tables/teb-variants.md" teb-bench 'mumps|limited_memory' "$out/teb.json"

py apply "$tables" docs/RESULTS.md docs/PERFORMANCE.md
step "done in $(( ($(date +%s) - started) / 60 )) min $(( ($(date +%s) - started) % 60 )) s ($([[ $full == 1 ]] && echo full || echo quick)); outputs in $out"
