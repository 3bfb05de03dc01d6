#!/usr/bin/env python3
"""SIGKILL at random moments: every run folder left behind must still read cleanly.

    sigkill_e2e.py [--runs N] [--seed S] [--latest-s T]   (env: FIDSEEK, FIDSEEK_SIM, SCENARIO,
                                                             CONFIG)

N times (default 5): a fresh `fidseek-sim serve --world`, `fidseek --headless --run` against it,
SIGKILL after a random time in [0.1, T] s from its start (T = 6 s: start-up, bring-up and the
first searches; seeded, so one seed gives one set of moments). Then the run folder, if one was
made, must hold:

  - events.log with at most one partial (unterminated) trailing line; every complete line a
    valid record (check_run_log.check_line), the first one the header;
  - events in order: cycle numbers never decrease, input records' times increase, events' times
    never decrease (an event carries its own time, e.g. the sensor edge's, which may be earlier
    than its cycle's input record), the cycle-0 notes and start-up faults excepted;
  - summary.json absent or complete (valid JSON with an outcome); a leftover summary.json.tmp is
    allowed (the rename never happened).

Why a partial line can exist at all: each record is one write(2) on an O_APPEND file, so a kill
cannot tear a record; the check allows one anyway because a power cut could (firmware/README.md).
"""
import argparse
import json
import os
import random
import shutil
import signal
import subprocess
import sys
import tempfile
import time

E2E_DIR = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, E2E_DIR)
import check_run_log  # noqa: E402


def wait_for(predicate, timeout_s):
    end = time.monotonic() + timeout_s
    while time.monotonic() < end:
        if predicate():
            return True
        time.sleep(0.02)
    return False


def check_folder(folder):
    """'' when the folder is consistent, else what is wrong."""
    log = os.path.join(folder, "events.log")
    if not os.path.isfile(log):
        return "no events.log"
    data = open(log, "rb").read()
    lines = data.split(b"\n")
    partial = lines.pop()  # after the last newline: b"" or one unterminated record
    complete = [line.decode("ascii") for line in lines]
    if not complete:
        return "" if partial == b"" or len(partial) < 4096 else "no complete line"
    if not complete[0].startswith("N 0 0 fidseek "):
        return f"first line is not the header: {complete[0][:60]!r}"
    last_cycle = 0
    last_time = {"I": -1.0, "E": -1.0}  # per kind: an event carries its own time (an edge's)
    for n, line in enumerate(complete, start=1):
        try:
            check_run_log.check_line(n, line)
        except SystemExit:
            return f"events.log:{n}: not a valid record: {line[:80]!r}"
        fields = line.split(" ")
        kind, cycle, t = fields[0], int(fields[1]), float(fields[2])
        if cycle == 0 and kind in "NF":
            continue  # the header and start-up notes and faults, before the first cycle
        if cycle < last_cycle:
            return f"events.log:{n}: cycle {cycle} after cycle {last_cycle}"
        if kind in last_time:
            if t < last_time[kind] or (kind == "I" and t == last_time[kind]):
                return f"events.log:{n}: {kind} record at t {t} after one at {last_time[kind]}"
            last_time[kind] = t
        last_cycle = cycle
    summary = os.path.join(folder, "summary.json")
    if os.path.exists(summary):
        try:
            if "outcome" not in json.load(open(summary)):
                return "summary.json has no outcome"
        except ValueError as e:
            return f"summary.json is not complete JSON: {e}"
    return ""


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--runs", type=int, default=5)
    parser.add_argument("--seed", type=int, default=10)
    parser.add_argument("--latest-s", type=float, default=6.0)
    args = parser.parse_args()
    env = {k: os.environ[k] for k in ("FIDSEEK", "FIDSEEK_SIM", "SCENARIO", "CONFIG")}
    rng = random.Random(args.seed)
    work = tempfile.mkdtemp(prefix="fidseek-sigkill.")
    failures = 0
    partial_lines = 0
    with_summary = 0
    try:
        for run in range(1, args.runs + 1):
            d = os.path.join(work, f"run{run}")
            os.makedirs(d)
            serve = subprocess.Popen([env["FIDSEEK_SIM"], "serve", "--world", "--scenario",
                                      env["SCENARIO"], "--link-dir", d],
                                     stdout=open(d + ".serve.out", "w"),
                                     stderr=open(d + ".serve.err", "w"))
            try:
                if not wait_for(lambda: os.path.exists(os.path.join(d, "sensor.sock")), 10):
                    print(f"sigkill: run {run}: serve did not come up")
                    failures += 1
                    continue
                log_dir = os.path.join(d, "logs")
                at = rng.uniform(0.1, args.latest_s)
                fidseek = subprocess.Popen(
                    [env["FIDSEEK"], "--headless", "--run", "--config", env["CONFIG"],
                     "--pioneer-port", os.path.join(d, "pioneer"),
                     "--cyton-port", os.path.join(d, "cyton"),
                     "--sensor-socket", os.path.join(d, "sensor.sock"), "--log-dir", log_dir,
                     "--speed", "3"], stdout=subprocess.DEVNULL, stderr=open(d + ".err", "w"))
                time.sleep(at)
                alive = fidseek.poll() is None
                fidseek.send_signal(signal.SIGKILL)
                fidseek.wait(10)
                folders = [os.path.join(log_dir, f) for f in os.listdir(log_dir)] \
                    if os.path.isdir(log_dir) else []
                problems = [p for p in (check_folder(f) for f in folders) if p]
                for f in folders:
                    log = os.path.join(f, "events.log")
                    if os.path.isfile(log):
                        data = open(log, "rb").read()
                        partial_lines += bool(data) and not data.endswith(b"\n")
                    with_summary += os.path.exists(os.path.join(f, "summary.json"))
                records = sum(open(os.path.join(f, "events.log"), "rb").read().count(b"\n")
                              for f in folders if os.path.isfile(os.path.join(f, "events.log")))
                state = "killed" if alive else "had already exited"
                print(f"sigkill: run {run}: {state} at {at:.2f} s, {len(folders)} folder(s), "
                      f"{records} records: {'; '.join(problems) or 'consistent'}", flush=True)
                failures += bool(problems)
            finally:
                serve.send_signal(signal.SIGTERM)
                try:
                    serve.wait(5)
                except subprocess.TimeoutExpired:
                    serve.kill()
    finally:
        if os.environ.get("KEEP_WORK") != "1":
            shutil.rmtree(work, ignore_errors=True)
    print(f"sigkill: {args.runs - failures} of {args.runs} killed runs left consistent logs "
          f"({partial_lines} with a partial last line, {with_summary} with a summary)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
