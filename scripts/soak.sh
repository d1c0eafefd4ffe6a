#!/usr/bin/env bash
# Soak: many generated rooms through `lightnav run`, one process per room, counting what must never
# happen (crashes, hangs, internal errors, NaN or infinite numbers in the outputs, collisions) and how
# the runs ended. docs/RELIABILITY.md "Soak" has the counts measured with it. Not part of CI (long).
#
#   bash scripts/soak.sh MODE N [LOCAL_PLANNER] [SEED]
#     MODE           truth (planner and controller on the true pose) | vslam (the camera tracker in the loop)
#     N              rooms (lightnav generate --random N --seed SEED; default seed 1)
#     LOCAL_PLANNER  none (default) | teb
#   Environment: LIGHTNAV (the binary, default build/apps/lightnav/lightnav), SOAK_OUT (default
#   runs/soak-MODE-LOCAL_PLANNER-SEED), SOAK_PLANNER (default cbf), SOAK_TIMEOUT (s per run: 300
#   truth, 3600 vslam), SOAK_MINUTES (start no new room after this many minutes: the summary then
#   counts the rooms that ran; default no limit).
# Writes SOAK_OUT/soak.csv (one row per room) and SOAK_OUT/summary.txt; keeps the output folders of
# the runs that failed a check (SOAK_OUT/runs/<room>), deletes the others. Exits 1 if any check
# failed (crash, hang, exit 1 or 2, missing output, NaN, collision), else 0.
set -euo pipefail
cd "$(dirname "$0")/.."

mode=${1:?usage: soak.sh truth|vslam N [none|teb] [SEED]}
rooms=${2:?usage: soak.sh truth|vslam N [none|teb] [SEED]}
local_planner=${3:-none}
seed=${4:-1}
case "$mode" in truth | vslam) ;; *) echo "soak.sh: MODE '$mode': expected truth or vslam" >&2; exit 2 ;; esac
case "$local_planner" in none | teb) ;; *) echo "soak.sh: LOCAL_PLANNER '$local_planner': expected none or teb" >&2; exit 2 ;; esac
[[ "$rooms" =~ ^[0-9]+$ && "$rooms" -ge 1 ]] || { echo "soak.sh: N '$rooms': expected a whole number >= 1" >&2; exit 2; }
bin=${LIGHTNAV:-build/apps/lightnav/lightnav}
[[ -x "$bin" ]] || { echo "soak.sh: $bin: no lightnav binary (build it, or set LIGHTNAV)" >&2; exit 2; }
out=${SOAK_OUT:-runs/soak-$mode-$local_planner-$seed}
planner=${SOAK_PLANNER:-cbf}
if [[ "$mode" == truth ]]; then limit=${SOAK_TIMEOUT:-300}; else limit=${SOAK_TIMEOUT:-3600}; fi

rm -rf "$out"
mkdir -p "$out/runs"
"$bin" generate --random "$rooms" --seed "$seed" --out "$out/scenarios" >/dev/null

# One room: exit code, reason, collisions, and whether any number written is NaN/inf (metrics.json
# may hold null only where metrics.json documents it: time_to_goal_s off the goal, the tracker's
# figures without a tracker or a relocalisation, min_time_to_collision_s when nothing was ever near).
check_outputs() {
  python3 - "$1" <<'EOF'
import json, math, os, sys
d = sys.argv[1]
allowed_null = {"time_to_goal_s", "ate_rmse_m", "reloc_error_m", "reloc_error_deg", "reloc_time_s",
                "min_time_to_collision_s"}
m = json.load(open(os.path.join(d, "metrics.json")))
bad = [k for k, v in m.items()
       if (v is None and k not in allowed_null) or (isinstance(v, float) and not math.isfinite(v))]
if m.get("goal_reached") and m.get("time_to_goal_s") is None: bad.append("time_to_goal_s")
with open(os.path.join(d, "trajectory.csv")) as f:
    next(f)
    for line in f:
        if any(not math.isfinite(float(c)) for c in line.strip().split(",")):
            bad.append("trajectory.csv"); break
print(m["reason"], m["collisions"], "nan:" + "+".join(bad) if bad else "finite", sep=",")
EOF
}

echo "room,exit,reason,collisions,numbers,wall_s" >"$out/soak.csv"
start=$(date +%s)
for i in $(seq 0 $((rooms - 1))); do
  ini="$out/scenarios/random_${seed}_$i.ini"
  room=$(basename "$ini" .ini)
  if [[ -n "${SOAK_MINUTES:-}" && $(( $(date +%s) - start )) -ge $(( SOAK_MINUTES * 60 )) ]]; then
    echo "soak.sh: $SOAK_MINUTES minutes up after $i of $rooms rooms" >&2
    break
  fi
  dir="$out/runs/$room"
  t0=$(date +%s.%N)
  set +e
  timeout "$limit" "$bin" run "$ini" --localization "$mode" --planner "$planner" --local-planner "$local_planner" \
    --out "$dir" >"$out/runs/$room.log" 2>&1
  code=$?
  set -e
  wall=$(awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN { printf "%.2f", b - a }')
  if [[ ( $code -eq 0 || $code -eq 3 ) && -f "$dir/metrics.json" ]]; then
    row=$(check_outputs "$dir")
  else
    row="none,,"  # crashed (>= 128), hung (124), internal error (1), bad input (2) or no metrics.json
  fi
  echo "$room,$code,$row,$wall" >>"$out/soak.csv"
  if [[ $code -le 3 && $code -ne 1 && $code -ne 2 && "$row" == *",0,finite" ]]; then rm -rf "$dir" "$out/runs/$room.log"; fi
done

python3 - "$out" "$mode" "$local_planner" "$planner" "$seed" "$(( $(date +%s) - start ))" <<'EOF' | tee "$out/summary.txt"
import collections, csv, sys
out, mode, local, planner, seed, wall = sys.argv[1:]
rows = list(csv.DictReader(open(out + "/soak.csv")))
n = len(rows)
if n == 0: sys.exit("soak: no room ran")
code = collections.Counter(r["exit"] for r in rows)
reasons = collections.Counter(r["reason"] for r in rows)
crashes = sum(int(r["exit"]) >= 128 for r in rows)
hangs = code["124"]
internal = code["1"]
bad_input = code["2"]
missing = sum(r["reason"] == "none" and r["exit"] in ("0", "3") for r in rows)
nan = sum(r["numbers"].startswith("nan") for r in rows)
collided = sum(r["collisions"] not in ("", "0") for r in rows)
print(f"soak: {n} rooms (the first {n} of lightnav generate --random N --seed {seed}), localization {mode}, planner {planner}, local planner {local}")
print(f"  goal reached     {reasons['goal']} ({100.0 * reasons['goal'] / n:.1f} %)")
for k in sorted(reasons):
    if k not in ("goal", "none"): print(f"  {k:<16} {reasons[k]}")
print(f"  runs with a collision {collided}")
print(f"  crashes (signal) {crashes}, hangs (timeout) {hangs}, internal errors (exit 1) {internal}, bad input (exit 2) {bad_input}, missing outputs {missing}")
print(f"  runs with NaN/inf in metrics.json or trajectory.csv {nan}")
print(f"  wall time {wall} s")
sys.exit(1 if crashes or hangs or internal or bad_input or missing or nan or collided else 0)
EOF
