#!/usr/bin/env python3
"""Checks the data a fidseek-sim report drew its figures from against the run log itself.

usage: check_report_data.py RUN_FOLDER REPORT_FOLDER [--truth WORLD_TRUTH] [--scenario TOML]

Everything expected is recomputed here from events.log, config.toml and summary.json (and
the world's truth file), without the report's code:
  hits.dat       one row per 'intercepted' E line, same fiducial, time and position; e_i = the
                 distance from that position to p_i of config.toml
  points.dat     the rows marked reached are the 'point_reached' E lines, in order
  fiducials.dat  per fiducial: intercepted flag, e_i, points tried (point_reached events),
                 plans (search_started + replanned events); t_i against summary.json
  path.dat       the odometry of every I line with a valid base, in order
  jitter.dat     the histogram of consecutive I-line periods minus 1/rate_hz, 0.25 ms bins
  report.md      the run's mean and worst e_i as the table rounds them
  truth          fiducials.dat's true positions are the scenario's; truth-path.dat lies inside
                 the run's time span; each hit is a world rising edge of that fiducial within
                 2 ms on CLOCK_MONOTONIC (via the log's epoch note), as report.md says
A log cut mid-line (a killed run) is read up to its last complete line, as the report must.
Prints one line of what was checked; exit 1 naming the first mismatch.
"""
import argparse
import json
import math
import os
import sys
import tomllib

EXACT = 1e-12


def fail(message):
    print(f"check_report_data: {message}", file=sys.stderr)
    sys.exit(1)


def close(a, b, tol=EXACT):
    if math.isnan(a) or math.isnan(b):
        return math.isnan(a) and math.isnan(b)
    return abs(a - b) <= tol * max(1.0, abs(a), abs(b))


def read_rows(path):
    rows = []
    with open(path) as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            rows.append(line.split())
    return rows


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("run")
    parser.add_argument("report")
    parser.add_argument("--truth")
    parser.add_argument("--scenario")
    args = parser.parse_args()

    with open(os.path.join(args.run, "events.log"), "rb") as f:
        data = f.read()
    complete_lines = data.decode("ascii", "replace").split("\n")[:-1]  # the cut tail left out
    header = complete_lines[0].split(" ")
    rate_hz = float(header[header.index("rate_hz") + 1])
    with open(os.path.join(args.run, "config.toml"), "rb") as f:
        config = tomllib.load(f)
    nominal = list(zip(config["fiducials"]["x_m"], config["fiducials"]["y_m"]))

    inputs, hits, reached, plans, points_tried = [], [], [], [0] * len(nominal), [0] * len(nominal)
    for line in complete_lines[1:]:
        f = line.split(" ")
        if f[0] == "I":
            inputs.append((float(f[2]), int(f[3]), float(f[4]), float(f[5])))
        elif f[0] == "E":
            # E lines number fiducials from 1 (0: none); fid is the index from 0, as in the .dat files
            kind, fid, x, y = f[3], int(f[4]) - 1, float(f[7]), float(f[8])
            if kind == "intercepted":
                hits.append((fid, float(f[2]), x, y))
            elif kind == "point_reached":
                reached.append((fid, x, y))
                points_tried[fid] += 1
            elif kind in ("search_started", "replanned"):
                plans[fid] += 1

    # hits.dat
    rows = read_rows(os.path.join(args.report, "hits.dat"))
    if len(rows) != len(hits):
        fail(f"hits.dat has {len(rows)} rows, the log {len(hits)} intercepted events")
    errors = {}
    for row, (fid, t, x, y) in zip(rows, hits):
        e = math.hypot(x - nominal[fid][0], y - nominal[fid][1])
        errors[fid] = e
        got = [int(row[0])] + [float(v) for v in row[1:5]]
        if got[0] != fid or not all(close(a, b) for a, b in zip(got[1:], [t, x, y, e])):
            fail(f"hits.dat row {row} != log ({fid}, {t}, {x}, {y}) with e_i {e}")

    # points.dat: the reached ones, in execution order
    rows = [r for r in read_rows(os.path.join(args.report, "points.dat")) if r[5] == "1"]
    if len(rows) != len(reached):
        fail(f"points.dat marks {len(rows)} points reached, the log has {len(reached)} "
             "point_reached events")
    for row, (fid, x, y) in zip(rows, reached):
        if int(row[3]) != fid or not close(float(row[6]), x) or not close(float(row[7]), y):
            fail(f"points.dat row {row} != point_reached ({fid}, {x}, {y})")
    orders = [int(r[0]) for r in read_rows(os.path.join(args.report, "points.dat"))]
    if orders != sorted(orders):
        fail("points.dat is not in execution order")

    # fiducials.dat
    summary_path = os.path.join(args.run, "summary.json")
    summary = json.load(open(summary_path)) if os.path.isfile(summary_path) else None
    rows = read_rows(os.path.join(args.report, "fiducials.dat"))
    if len(rows) != len(nominal):
        fail(f"fiducials.dat has {len(rows)} rows for {len(nominal)} fiducials")
    for i, row in enumerate(rows):
        hit = i in errors
        if int(row[3]) != (1 if hit else 0):
            fail(f"fiducials.dat: fiducial {i} intercepted={row[3]}, the log says {hit}")
        if hit and not close(float(row[5]), errors[i], 1e-9):
            fail(f"fiducials.dat: fiducial {i} e_i {row[5]} != {errors[i]} recomputed")
        if int(row[6]) != points_tried[i] or int(row[7]) != plans[i]:
            fail(f"fiducials.dat: fiducial {i} points/plans {row[6]}/{row[7]}, the log "
                 f"{points_tried[i]}/{plans[i]}")
        if summary is not None and hit:
            t_summary = summary["fiducials"][i]["search_time_s"]
            if not close(float(row[4]), t_summary, 1e-8):  # the summary prints %.9g
                fail(f"fiducials.dat: fiducial {i} t_i {row[4]} != summary.json {t_summary}")

    # path.dat: odometry of every I line with a valid base
    rows = read_rows(os.path.join(args.report, "path.dat"))
    odometry = [(t, x, y) for (t, valid, x, y) in inputs if valid == 1]
    if len(rows) != len(odometry):
        fail(f"path.dat has {len(rows)} rows, the log {len(odometry)} cycles with odometry")
    for row, (t, x, y) in zip(rows, odometry):
        if not (close(float(row[0]), t) and close(float(row[1]), x) and close(float(row[2]), y)):
            fail(f"path.dat row {row[:3]} != I line ({t}, {x}, {y})")

    # jitter.dat: histogram of the periods
    counts = {}
    for (a, b) in zip(inputs, inputs[1:]):
        jitter_ms = (b[0] - a[0] - 1.0 / rate_hz) * 1e3
        low = math.floor(jitter_ms / 0.25) * 0.25
        counts[round(low, 6)] = counts.get(round(low, 6), 0) + 1
    got = {round(float(r[0]), 6): int(r[3]) for r in read_rows(os.path.join(args.report, "jitter.dat"))
           if int(r[3]) > 0}
    if got != counts:
        fail(f"jitter.dat {got} != periods recomputed {counts}")

    # report.md: the run's mean and worst e_i, rounded as the table shows them
    report = open(os.path.join(args.report, "report.md")).read()
    if errors:
        mean = sum(errors.values()) / len(errors)
        expected = f"e_i mean {mean * 1000:.1f} mm, worst {max(errors.values()) * 1000:.1f} mm"
        if expected not in report:
            fail(f"report.md lacks '{expected}'")

    truth_note = "no truth"
    if args.truth:
        with open(args.scenario, "rb") as f:
            scenario = tomllib.load(f)
        true_fiducials = list(zip(scenario["fiducials"]["x_m"], scenario["fiducials"]["y_m"]))
        for i, row in enumerate(read_rows(os.path.join(args.report, "fiducials.dat"))):
            if not (close(float(row[8]), true_fiducials[i][0]) and
                    close(float(row[9]), true_fiducials[i][1])):
                fail(f"fiducials.dat: fiducial {i} true position {row[8:10]} != scenario")
        truth_rows = read_rows(os.path.join(args.report, "truth-path.dat"))
        if len(truth_rows) < 10:
            fail(f"truth-path.dat has only {len(truth_rows)} rows")
        first, last = inputs[0][0], inputs[-1][0]
        if not all(first <= float(r[0]) <= last for r in truth_rows):
            fail("truth-path.dat has rows outside the run's time span")
        # The sensor line carries the world's edge instants: each logged hit is a world rising
        # edge of the same fiducial on CLOCK_MONOTONIC, and the report names that reflector.
        epoch = None
        for line in complete_lines:
            if " mission clock epoch CLOCK_MONOTONIC " in line:
                epoch = float(line.split(" ")[7])
        if epoch is None:
            fail("events.log has no mission clock epoch note")
        edges = [l.split() for l in open(args.truth) if l.startswith("edge ")]
        rising = [(float(e[1]), int(e[3])) for e in edges if e[2] == "1"]
        fiducial_table = report.split("## Fiducials")[1].split("## Plans")[0]
        rows = {int(r.split("|")[1]): r for r in fiducial_table.split("\n")
                if r.startswith("| ") and r.split("|")[1].strip().isdigit()}
        for fid, t, _, _ in hits:
            near = min(rising, key=lambda e: abs(e[0] - (epoch + t)), default=None)
            if near is None or abs(near[0] - (epoch + t)) > 0.002 or near[1] != fid:
                fail(f"hit of fiducial {fid} at {t} s: no world rising edge of it within 2 ms "
                     f"(nearest {near})")
            if not rows.get(fid + 1, "").rstrip().endswith(f"| fiducial {fid + 1} |"):
                fail(f"report.md row of fiducial {fid + 1} does not name it as the lit reflector")
        truth_note = f"{len(truth_rows)} truth poses, {len(hits)} hits on world edges"

    print(f"check_report_data: {len(hits)} hits, {len(reached)} points reached, "
          f"{len(odometry)} path rows, {len(inputs) - 1} periods, {truth_note}: all match the log")


if __name__ == "__main__":
    main()
