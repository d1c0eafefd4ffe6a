#!/usr/bin/env python3
"""Turns the outputs of scripts/results.sh's experiments into the markdown tables of docs/RESULTS.md
and docs/PERFORMANCE.md, and writes them between the docs' markers.

  results_tables.py TABLE NAME KIND ARGS...   write the table NAME (KIND: see MAKERS) to TABLE
  results_tables.py apply TABLE_DIR DOC...    replace, in each DOC, the text between
                                              <!-- results:NAME begin --> and <!-- results:NAME end -->
                                              by TABLE_DIR/NAME.md where that file exists

Only the standard library: python3 is on every Debian machine, no pip packages needed.
"""
import glob
import json
import os
import re
import statistics
import sys


def load(path):
    with open(path) as f:
        return json.load(f)


def table(header, rows):
    out = "| " + " | ".join(header) + " |\n|" + "---|" * len(header) + "\n"
    for r in rows:
        out += "| " + " | ".join(str(c) for c in r) + " |\n"
    return out


def cm(m):
    return "n/a" if m is None else f"{100 * m:.2f}"


# --- lightnav bench: the sections of bench.md ---------------------------------------------------

def bench_section(bench_md, heading):
    """The table under '## heading' in a bench.md."""
    text = open(bench_md).read()
    m = re.search(r"^## " + re.escape(heading) + r"\n\n((?:\|.*\n)+)", text, re.M)
    if not m:
        sys.exit(f"results_tables: {bench_md}: no '## {heading}' table")
    return m.group(1)


def make_bench_planners(bench_md):
    return bench_section(bench_md, "Per planner")


def make_bench_targets(bench_md):
    return bench_section(bench_md, "Per scenario, target and planner")


def make_bench_pipeline(bench_md):
    """The tables of a `lightnav bench --pipeline full` bench.md: the maps (summary and per room) and
    the runs by start."""
    text = open(bench_md).read()
    out = []
    for heading in ("Full pipeline: the maps", "Full pipeline: the runs by start"):
        m = re.search(r"^## " + re.escape(heading) + r"\n(.*?)(?=^## |\Z)", text, re.M | re.S)
        if not m:
            sys.exit(f"results_tables: {bench_md}: no '## {heading}' section")
        out += re.findall(r"(?:^\|.*\n)+", m.group(1), re.M)
    return "\n".join(out)


# --- scaling_study: its printed table ------------------------------------------------------------

def make_scaling(stdout_file):
    return "".join(l for l in open(stdout_file) if l.startswith("|"))


# --- lightnav track: metrics.json per run ---------------------------------------------------------

def make_track(*groups):
    """groups: LABEL=GLOB of track output folders (one per seed); one row per label."""
    rows = []
    for g in groups:
        label, pattern = g.split("=", 1)
        ms = [load(os.path.join(d, "metrics.json")) for d in sorted(glob.glob(pattern))]
        if not ms:
            sys.exit(f"results_tables: no track output for {pattern}")
        ates = [m.get("ate_rmse_m") for m in ms]
        seeds = ", ".join(str(m["seed"]) for m in ms)
        if any(a is None for a in ates):
            ate = "n/a (no ground truth)"
        elif len(ates) == 1:
            ate = cm(ates[0])
        else:
            ate = f"{cm(statistics.mean(ates))} ({cm(min(ates))}-{cm(max(ates))})"
        lost = "/".join(str(m["lost_frames"]) for m in ms)
        rows.append([label, "on" if ms[0]["epipolar_culling"] else "off", seeds, ms[0]["frames"], lost,
                     ate, f"{statistics.median(m['frames_per_s'] for m in ms):.1f}"])
    return table(["sequence", "culling", "seeds", "frames", "lost frames", "ATE RMSE (cm, mean (min-max) over the seeds)",
                  "frames/s (median)"], rows)


# --- lightnav run: metrics.json per run ------------------------------------------------------------

def run_rows(pattern):
    ms = [load(f) for f in sorted(glob.glob(os.path.join(pattern, "metrics.json")))]
    if not ms:
        sys.exit(f"results_tables: no run output for {pattern}")
    return ms


def make_vslam_loop(pattern):
    rows = []
    for m in run_rows(pattern):
        rows.append([m["target"], m["seed"], m["reason"], m["collisions"], m["lost_frames"], f"{m['time_to_goal_s']:.2f}",
                     cm(m["ate_rmse_m"]), cm(m["max_pose_error_m"]), f"{m['real_time_factor']:.2f}"])
    return table(["target", "seed", "reason", "collisions", "lost frames", "time (s)", "tracker ATE (cm)",
                  "max pose error (cm)", "real-time factor"], rows)


def make_teb_loop(pattern):
    rows = []
    for m in run_rows(pattern):
        reloc = "n/a"
        if m.get("reloc_error_m") is not None:
            reloc = f"{1000 * m['reloc_error_m']:.1f} / {m['reloc_error_deg']:.2f}"
        rows.append([m["scenario"], m["target"], m["reason"], m["collisions"], f"{m['time_to_goal_s']:.2f}",
                     f"{m['min_clearance_m']:.3f}", cm(m["ate_rmse_m"]), reloc, f"{m['wall_time_s']:.1f}",
                     f"{m['real_time_factor']:.2f}"])
    return table(["scenario", "target", "reason", "collisions", "time (s)", "min clearance (m)", "tracker ATE (cm)",
                  "relocalisation error (mm / deg)", "wall (s)", "real-time factor"], rows)


# --- lightnav map: metrics.json per drive ------------------------------------------------------------

def make_mapping(*runs):
    """runs: LABEL=DIR of lightnav map outputs."""
    rows = []
    for r in runs:
        label, d = r.rsplit("=", 1)  # a label may hold "=", a path does not
        m = load(os.path.join(d, "metrics.json"))
        g = lambda k, f="{:.3f}": "n/a" if m.get(k) is None else f.format(m[k])
        how = (f"explored, {m['goals_reached'] + m['goals_given_up']} goals ({m['exploration_end']})"
               if m.get("strategy") == "explore" else f"{m['waypoints_reached']} of {m['waypoints']} waypoints")
        rows.append([label, m["reason"], how, g("sim_time_s", "{:.0f}"), m["collisions"], m["frames"],
                     m["lost_frames"], m["atlas_keyframes"], g("path_length_m", "{:.1f}"), cm(m["ate_rmse_m"]),
                     cm(m["map_ate_rmse_m"]), cm(m["max_pose_error_m"]), g("occupied_iou"), g("coverage"), m["obstacles_found"],
                     cm(m["max_centre_error_m"]), cm(m["max_size_error_m"]), m["loop_closures"], g("wall_time_s", "{:.0f}"),
                     g("real_time_factor", "{:.2f}")])
    return table(["drive", "reason", "how", "simulated (s)", "collisions", "frames", "lost frames", "atlas keyframes", "path (m)",
                  "tracker ATE (cm)", "frames at anchors ATE (cm)", "max pose error (cm)", "occupied IoU", "coverage", "rectangles",
                  "max centre error (cm)", "max size error (cm)", "loop closures", "wall (s)", "real-time factor"], rows)


def make_explore_rooms(pattern):
    """pattern: a glob of lightnav map output dirs (one per random room): a row per room and the
    share of rooms meeting each bar."""
    import glob
    import statistics
    dirs = sorted(d for d in glob.glob(pattern) if os.path.exists(os.path.join(d, "metrics.json")))
    rows, ms = [], []
    for d in dirs:
        m = load(os.path.join(d, "metrics.json"))
        ms.append(m)
        rows.append([m["scenario"], m["reason"], m["exploration_end"] or "-", f"{m['sim_time_s']:.0f}", f"{m['wall_time_s']:.0f}",
                     f"{m['coverage']:.3f}", f"{m['occupied_iou']:.3f}", m["obstacles_found"], cm(m["map_ate_rmse_m"]),
                     cm(m["ate_rmse_m"]), m["loop_closures"], m["collisions"]])
    out = table(["room", "reason", "exploring ended", "simulated (s)", "wall (s)", "coverage", "occupied IoU", "rectangles",
                 "map ATE (cm)", "tracker ATE (cm)", "loops closed", "collisions"], rows)
    if ms:
        n = len(ms)
        complete = sum(m["coverage"] >= 0.95 for m in ms)
        both = sum(m["coverage"] >= 0.95 and m["occupied_iou"] >= 0.85 for m in ms)
        out += (f"\n{n} rooms: {complete} complete (coverage >= 0.95), {both} also with occupied IoU >= 0.85; "
                f"{sum(m['reason'] == 'done' for m in ms)} exit 0; map ATE median {100 * statistics.median(m['map_ate_rmse_m'] for m in ms):.2f} cm; "
                f"simulated time median {statistics.median(m['sim_time_s'] for m in ms):.0f} s, wall / simulated median "
                f"{statistics.median(m['wall_time_s'] / m['sim_time_s'] for m in ms if m['sim_time_s'] > 0):.2f}; "
                f"{sum(m['collisions'] for m in ms)} collisions.\n")
    return out


# --- Google Benchmark JSON ------------------------------------------------------------------------

def gbench(files):
    """name -> the benchmark's median aggregate (or its only run, without repetitions)."""
    out = {}
    for f in files:
        for b in load(f)["benchmarks"]:
            name = re.sub(r"/(iterations|min_time|real_time|repeats)(:[^/]*)?", "", b.get("run_name", b["name"]))
            if b.get("run_type") == "aggregate":
                if b.get("aggregate_name") == "median":
                    out[name] = b
            elif name not in out:
                out[name] = b
    return out


def ms(b, which="real_time"):
    scale = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}[b["time_unit"]]
    return b[which] * scale


def fmt_ms(v):
    return f"{v:.3g}" if v < 100 else f"{v:.0f}"


def make_gbench_rows(spec, *files):
    """spec: [[label, benchmark name, value kind, note], ...]; kinds: 'ms' (wall, CPU in
    brackets), 'us', 'ms+fps' (per item and items/s), or 'counter:NAME'."""
    bs = gbench(files)
    rows = []
    for label, name, kind, note in spec:
        b = bs.get(name)
        if b is None:
            rows.append([label, "not run", "", note])
            continue
        steps = ""
        for c in ("qp_steps", "rollout_steps", "skeleton_cells"):
            if c in b:
                steps = f"{b[c]:.0f}"
        if kind == "us":
            val = f"{fmt_ms(1000 * ms(b))} µs"
        elif kind == "ms+fps":
            val = f"{fmt_ms(ms(b))} ms | {b['items_per_second']:.0f}" if "items_per_second" in b else f"{fmt_ms(ms(b))} ms |"
        else:
            val = f"{fmt_ms(ms(b))} ms ({fmt_ms(ms(b, 'cpu_time'))})"
        rows.append([label, val, steps, note])
    return rows


PLANNING = [
    ["cbf plan t0, active-set QP (default)", "BM_CbfPlan/active_set_t0", "ms", "includes the guide route searches"],
    ["cbf plan t1, active-set QP", "BM_CbfPlan/active_set_t1", "ms", ""],
    ["cbf plan t2, active-set QP", "BM_CbfPlan/active_set_t2", "ms", ""],
    ["cbf plan t3, active-set QP", "BM_CbfPlan/active_set_t3", "ms", ""],
    ["cbf plan t1, Ipopt QP", "BM_CbfPlan/ipopt_t1", "ms", ""],
    ["one CLF-CBF-QP solve, active set", "BM_ClfCbfQpSolve/active_set", "us", "a state next to a table, 9 circles"],
    ["one CLF-CBF-QP solve, Ipopt", "BM_ClfCbfQpSolve/ipopt", "us", "the same QP"],
    ["apf plan t1", "BM_BaselinePlan/apf_t1", "ms", ""],
    ["apf plan t2", "BM_BaselinePlan/apf_t2", "ms", ""],
    ["voronoi plan t1", "BM_BaselinePlan/voronoi_t1", "ms", ""],
    ["voronoi plan t2", "BM_BaselinePlan/voronoi_t2", "ms", ""],
    ["voronoi grid + diagram (part of its plan)", "BM_VoronoiDiagram", "ms", "skeleton cells"],
]

RENDER = [
    ["paper room, 640x480, default sensor model (noise on), one core", "BM_PaperRoom_640x480_Noise", "a drive of 164 poses through the corridors"],
    ["paper room, 640x480, exact depth (no noise)", "BM_PaperRoom_640x480_Exact", ""],
    ["building one Renderer (scene + decoration textures)", "BM_PaperRoom_SceneBuild", "once per scenario"],
]

TRACKER = [
    ["`BM_TrackerFr1Rpy120`", "BM_TrackerFr1Rpy120", "the tracker on frames decoded beforehand (as a live camera delivers them), culling on"],
    ["`BM_TrackerFr1Rpy120NoCulling`", "BM_TrackerFr1Rpy120NoCulling", "the same without the epipolar culling"],
    ["`BM_TrackerFr1Rpy120FromFiles`", "BM_TrackerFr1Rpy120FromFiles", "**everything included**: read both PNGs, decode, track (what `lightnav track --tum --threads 1` does per frame)"],
    ["`BM_TrackFr1Rpy120Pipeline1Thread`", "BM_TrackFr1Rpy120Pipeline1Thread", "everything included on the frame pipeline, one thread (`lightnav track --tum --threads 1`)"],
    ["`BM_TrackFr1Rpy120Pipeline2Threads`", "BM_TrackFr1Rpy120Pipeline2Threads", "everything included, two threads: reading, decoding and ORB of the next frame on the second (`--threads 2`)"],
    ["`BM_TrackFr1Rpy120Pipeline3Threads`", "BM_TrackFr1Rpy120Pipeline3Threads", "**everything included, three threads** (the default on two cores): two prepare frames in turn, one tracks (`--threads 3`)"],
    ["`BM_FeatureExtraction`", "BM_FeatureExtraction", "ORB over the grid alone"],
    ["`BM_DecodeTumFrame`", "BM_DecodeTumFrame", "reading and decoding one frame's two PNGs (`TumSequence::loadInto`, buffers reused)"],
    ["`BM_DecodeTumFrameOpenCv`", "BM_DecodeTumFrameOpenCv", "the same two files through `cv::imread` (libpng + zlib)"],
]

MAPPING_BENCH = [
    ["inserting one frame, every 4th pixel (default)", "BM_InsertFrame/4", ""],
    ["inserting one frame, every 2nd pixel", "BM_InsertFrame/2", ""],
    ["MRPT's own scan insertion", "BM_InsertFrameMrptScan", ""],
    ["building the grid", "BM_GridFromBuilder", ""],
    ["costmap inflation", "BM_Inflate", ""],
    ["obstacle extraction", "BM_ExtractObstacles", ""],
    ["saving the three grid files", "BM_SaveGrid", ""],
]


def make_planning(*files):
    return table(["benchmark", "median wall (CPU)", "steps / cells", "note"], make_gbench_rows(PLANNING, *files))


def make_gbench_fps(spec, *files):
    bs = gbench(files)
    rows = []
    for label, name, note in spec:
        b = bs.get(name)
        if b is None:
            rows.append([label, "not run", "", note])
            continue
        per = ms(b)
        fps = ""
        if "items_per_second" in b:
            fps = f"{b['items_per_second']:.1f}"
            per = 1000.0 / b["items_per_second"]
        rows.append([label, f"{per:.2f} ms", fps, note])
    return table(["benchmark", "median per frame / call", "frames/s", "note"], rows)


def make_render(*files):
    return make_gbench_fps(RENDER, *files)


def make_tracker(*files):
    return make_gbench_fps(TRACKER, *files)


def make_mapping_bench(*files):
    return make_gbench_fps(MAPPING_BENCH, *files)


def make_teb_bench(only, *files):
    """only: a regular expression the benchmark names must match."""
    bs = gbench(files)
    rows = []
    for name, b in sorted(bs.items(), key=lambda kv: kv[0]):
        if not re.search(only, name):
            continue
        rows.append([f"`{name}`", f"{b['median_cpu_ms']:.2f} ms", f"{ms(b, 'cpu_time'):.2f} ms", f"{b['p90_cpu_ms']:.2f} ms",
                     f"{b['iterations']:.2f}", f"{b['poses']:.0f}", f"{100 * b['ok_fraction']:.0f} %", f"{b['driven_m']:.2f} m"])
    return table(["benchmark", "median cycle (`median_cpu_ms`)", "mean cycle (CPU)", "90th percentile", "Ipopt iterations",
                  "poses (mean)", "cycles Ok", "driven"], rows)


def make_reloc_bench(*files):
    bs = gbench(files)
    rows = []
    for name, b in bs.items():
        rows.append([f"`{name}`", f"{ms(b):.1f} ms", f"{100 * b['relocalized']:.0f} %", f"{100 * b['within_5cm_2deg']:.0f} %"])
    return table(["benchmark", "median per query", "relocalised (one frame)", "within 5 cm and 2 deg (one frame)"], rows)


def make_truth_loop(pattern):
    rows = []
    for m in run_rows(pattern):
        rows.append([m["target"], m["planner"], m["reason"], m["collisions"], f"{m['sim_time_s']:.2f}",
                     f"{1000 * m['wall_time_s']:.1f}", f"{m['real_time_factor']:.0f}"])
    return table(["target", "planner", "reason", "collisions", "simulated (s)", "wall (ms)", "real-time factor"], rows)


def make_teb_truth(*runs):
    """runs: LABEL=DIR of lightnav run outputs."""
    rows = []
    for r in runs:
        label, d = r.split("=", 1)
        m = load(os.path.join(d, "metrics.json"))
        rows.append([label, m["target"], m["reason"], m["collisions"], f"{m['time_to_goal_s']:.2f}",
                     f"{m['min_clearance_m']:.3f}", f"{m['wall_time_s']:.1f}", f"{m['real_time_factor']:.2f}"])
    return table(["run", "target", "reason", "collisions", "time (s)", "min clearance (m)", "wall (s)", "real-time factor"], rows)


def make_track_command(metrics, times_file):
    """metrics: the metrics.json of one of the runs (its frame count); times_file: lines 'THREADS SECONDS' of the whole command's
    wall clock (loading and writing included): per thread count the median, frames/s and the ratio to
    one thread."""
    runs = {}
    for line in open(times_file):
        parts = line.split()
        if len(parts) == 2:
            runs.setdefault(int(parts[0]), []).append(float(parts[1]))
    frames = load(metrics)["frames"]
    one = statistics.median(runs[1])
    rows = []
    for n in sorted(runs):
        m = statistics.median(runs[n])
        rows.append([f"`--threads {n}`", f"{m:.2f} s", f"{frames / m:.1f}", f"{one / m:.2f}x"])
    return table(["threads", "median wall clock (3 runs)", "frames/s", "speed-up over one thread"], rows)


def make_loop_threads(root):
    """root: run folders TARGET-threadsN-REP (N 1 and 0, REP 1 and 2): per target the median real-time
    factor with one thread and with the default, their ratio, and whether all four runs wrote the
    same trajectory.csv."""
    runs = {}
    for d in sorted(glob.glob(os.path.join(root, "*-threads*-*"))):
        target, threads, _ = os.path.basename(d).split("-")
        m = load(os.path.join(d, "metrics.json"))
        with open(os.path.join(d, "trajectory.csv"), "rb") as f:
            csv = f.read()
        runs.setdefault(target, {}).setdefault(threads, []).append((m, csv))
    if not runs:
        sys.exit(f"results_tables: no run output under {root}")
    rows = []
    for target in sorted(runs):
        one = statistics.median(m["real_time_factor"] for m, _ in runs[target]["threads1"])
        default = statistics.median(m["real_time_factor"] for m, _ in runs[target]["threads0"])
        csvs = {csv for group in runs[target].values() for _, csv in group}
        reason = runs[target]["threads0"][0][0]["reason"]
        rows.append([target, reason, f"{one:.2f}", f"{default:.2f}", f"{default / one:.2f}x",
                     "yes" if len(csvs) == 1 else f"no ({len(csvs)} different)"])
    return table(["target", "reason", "real-time factor, `--threads 1`", "real-time factor, default", "ratio",
                  "same trajectory.csv (4 runs)"], rows)


def counted(labels):
    """'a x2, b': each label once, in the order first met, with its count when above one."""
    counts = {}
    for label in labels:
        counts[label] = counts.get(label, 0) + 1
    return ", ".join(label + (f" x{n}" if n > 1 else "") for label, n in counts.items())


def make_movers(bench_csv):
    """bench_csv: a lightnav bench.csv of scenarios swept over obstacle.mover.speed (and seeds): per
    scenario, the runs at the goal, contacts, contacts begun while the car moved, and the speeds of
    the runs that did not reach the goal."""
    import csv
    groups = {}
    for r in csv.DictReader(open(bench_csv)):
        parts = r["scenario"].split("@")
        keys = dict(p.split("=", 1) for p in parts[1:])
        g = groups.setdefault(parts[0], {"runs": 0, "goal": 0, "coll": 0, "moving": 0, "missed": []})
        g["runs"] += 1
        ok = r["goal_reached"] == "true" and r["collisions"] == "0"
        g["goal"] += 1 if ok else 0
        g["coll"] += int(r["collisions"])
        g["moving"] += int(r["collisions_while_moving"])
        if not ok:
            g["missed"].append((keys.get("obstacle.mover.speed", "?"), r["reason"]))
    rows = []
    total = {"runs": 0, "goal": 0, "coll": 0, "moving": 0}
    for name, g in groups.items():
        by_speed = sorted(g["missed"], key=lambda m: float(m[0]) if m[0] != "?" else 0)
        missed = counted(f"{v} {why}" for v, why in by_speed)
        rows.append([name, g["runs"], g["goal"], g["coll"], g["moving"], missed or "-"])
        for k in total:
            total[k] += g[k]
    rows.append(["all", total["runs"], total["goal"], total["coll"], total["moving"], ""])
    return table(["scenario", "runs", "at the goal, no contact", "contacts", "contacts while moving",
                  "speeds (m/s) of the other runs"], rows)


def make_no_path(bench_csv):
    """bench_csv: a lightnav bench.csv: the runs by whether the exact shortest path around the SRP
    circles exists (its shortest_path_m column) and by how the run ended."""
    import csv
    counts, reasons = {}, []
    for r in csv.DictReader(open(bench_csv)):
        exact = "none" if r["shortest_path_m"] == "nan" else "exists"
        reason = r["reason"]
        if reason not in reasons:
            reasons.append(reason)
        counts[(exact, reason)] = counts.get((exact, reason), 0) + 1
    reasons.sort()
    rows = []
    for exact in ("exists", "none"):
        row = [counts.get((exact, why), 0) for why in reasons]
        rows.append([f"exact shortest path {exact}", sum(row)] + row)
    return table(["rooms", "runs"] + [f"reason `{why}`" for why in reasons], rows)


def make_wrong_belief(*groups):
    """groups: LABEL=BENCH_CSV, one row each: the runs, how they ended, the contacts and the
    smallest clearance of the car's body over all runs."""
    import csv
    rows = []
    for g in groups:
        label, path = g.rsplit("=", 1)
        runs = list(csv.DictReader(open(path)))
        if not runs:
            sys.exit(f"results_tables: {path}: no runs")
        goal = sum(r["reason"] == "goal" for r in runs)
        other = counted(sorted(r["reason"] for r in runs if r["reason"] != "goal")) or "-"
        contacts = sum(int(r["collisions"]) > 0 for r in runs)
        moving = sum(int(r["collisions_while_moving"]) > 0 for r in runs)
        clearance = min(float(r["min_clearance_m"]) for r in runs)
        rows.append([label, len(runs), goal, contacts, moving, f"{clearance:.3f}", other])
    return table(["belief", "runs", "at the goal", "runs with a contact", "contact while moving",
                  "min clearance (m, all runs)", "other endings"], rows)


def make_reloc_study(*runs):
    """runs: LABEL=FILE of reloc_study's standard output."""
    rows = []
    for r in runs:
        label, f = r.split("=", 1)
        text = open(f).read()
        one = re.search(r"^relocalised (\d+)/(\d+), within 5 cm and 2 deg (\d+); track\(\) median ([\d.]+) ms", text, re.M)
        turn = re.search(r"^with the turn search \(([\d.]+) deg steps\): relocalised (\d+)/(\d+), within 5 cm and 2 deg (\d+); median turn ([\d.]+) deg"
                         r"(?:; on the floor plane within 5 cm and 2 deg (\d+))?", text, re.M)
        if not one:
            sys.exit(f"results_tables: {f}: no reloc_study summary")
        row = [label, f"{one.group(1)} of {one.group(2)}", one.group(3)]
        row += [f"{turn.group(2)} of {turn.group(3)}", turn.group(4), turn.group(6) or "n/a", f"{turn.group(5)} deg"] if turn else ["n/a"] * 4
        row.append(f"{one.group(4)} ms")
        rows.append(row)
    return table(["queries", "relocalised (one frame)", "within 5 cm and 2 deg (one frame)", "relocalised (turn search)",
                  "within 5 cm and 2 deg (turn search)", "on the floor plane within 5 cm and 2 deg (turn search)", "median turn",
                  "track() median"], rows)


MAKERS = {
    "bench-planners": make_bench_planners,
    "bench-pipeline": make_bench_pipeline,
    "bench-targets": make_bench_targets,
    "no-path": make_no_path,
    "wrong-belief": make_wrong_belief,
    "scaling": make_scaling,
    "track": make_track,
    "vslam-loop": make_vslam_loop,
    "teb-loop": make_teb_loop,
    "mapping": make_mapping,
    "explore-rooms": make_explore_rooms,
    "planning": make_planning,
    "render": make_render,
    "tracker": make_tracker,
    "mapping-bench": make_mapping_bench,
    "teb-bench": make_teb_bench,
    "reloc-bench": make_reloc_bench,
    "truth-loop": make_truth_loop,
    "teb-truth": make_teb_truth,
    "reloc-study": make_reloc_study,
    "movers": make_movers,
    "track-command": make_track_command,
    "loop-threads": make_loop_threads,
}


def apply(table_dir, docs):
    for doc in docs:
        text = open(doc).read()
        names = re.findall(r"<!-- results:([\w-]+) begin -->", text)
        for name in names:
            path = os.path.join(table_dir, name + ".md")
            if not os.path.exists(path):
                continue
            body = open(path).read()
            pat = re.compile(r"(<!-- results:" + re.escape(name) + r" begin -->\n).*?(<!-- results:" + re.escape(name) + r" end -->)", re.S)
            if not pat.search(text):
                sys.exit(f"results_tables: {doc}: results:{name} has no end marker")
            text = pat.sub(lambda m: m.group(1) + body + m.group(2), text)
            print(f"results_tables: {doc}: {name}")
        with open(doc, "w") as f:
            f.write(text)


def main(argv):
    if len(argv) >= 3 and argv[0] == "apply":
        apply(argv[1], argv[2:])
    elif len(argv) >= 3 and argv[0] == "table":
        out, kind, args = argv[1], argv[2], argv[3:]
        text = MAKERS[kind](*args)
        with open(out, "w") as f:
            f.write(text)
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    main(sys.argv[1:])
