#!/usr/bin/env python3
"""Checks one fidseek run folder against the run-log format of firmware/README.md (v1).

usage: check_run_log.py FOLDER --method M [--completed | --stopped] [--min-intercepted N]

Every line of events.log must be complete (newline-terminated) and parse as one of the record
types N I E B A F P with the field counts the README gives; the first line is the header naming
the method. With --completed, summary.json must exist, say completed, name the method and carry
the same intercepted count as the log's 'intercepted' events, and name the devices (base
identity and limits from SYNC2/CONFIG, servos 0..7 with model and firmware, the sensor). With --stopped (a run killed from
outside), the summary may be present or not, but if present it must not say completed.
Prints one line: method, intercepted count, the last record type. Exit 1 with the reason on
any mismatch.
"""
import argparse
import json
import os
import re
import sys

EVENT_KINDS = {"run_started", "approach", "search_started", "point_reached", "replanned",
               "intercepted", "foreign_reflector", "missed", "waiting_for_reach", "plan_failed",
               "sensor_stuck", "run_finished", "run_aborted"}
DEVICES = {"base", "arm", "sensor", "loop", "signal", "operator"}


def fail(message):
    print(f"check_run_log: {message}", file=sys.stderr)
    sys.exit(1)


# The field grammar of firmware/README.md, "Record grammar" (firmware/run_record.cpp reads I
# lines by the same rules; tests/data/run_log_grammar.txt holds lines both must agree on).
COUNT = re.compile(r"0|[1-9][0-9]*")
REAL = re.compile(r"-?(0|[1-9][0-9]*)(\.[0-9]+)?([eE][+-]?[0-9]+)?")


def number(token, where):
    if not REAL.fullmatch(token) or abs(float(token)) == float("inf"):
        fail(f"{where}: '{token}' is not a finite decimal number")
    return float(token)


def flag(token, where):
    if token not in ("0", "1"):
        fail(f"{where}: '{token}' is not a 0/1 flag")


def count(token, where):
    if not COUNT.fullmatch(token):
        fail(f"{where}: '{token}' is not a count")
    return int(token)


def check_line(n, line):
    where = f"events.log:{n}"
    fields = line.split(" ")
    kind = fields[0]
    if kind not in "NIEBAFP" or len(kind) != 1 or len(fields) < 3:
        fail(f"{where}: not a record: {line!r}")
    count(fields[1], where)
    number(fields[2], where)
    rest = fields[3:]
    if kind == "I":
        # base_valid x y heading speed arm_valid q0..q6 level request n [edge_time rising] x n
        if len(rest) < 16:
            fail(f"{where}: input record with {len(rest)} fields")
        # rest: 0 base_valid, 1-4 x y heading speed, 5 arm_valid, 6-12 q, 13 level, 14 request,
        # 15 n, then n pairs (edge_time, rising)
        for i, token in enumerate(rest[:16]):
            if i in (0, 5, 13):
                flag(token, where)
            elif i in (14, 15):
                count(token, where)
            else:
                number(token, where)
        if int(rest[14]) > 1:
            fail(f"{where}: request {rest[14]} is not an OperatorRequest")
        edges = int(rest[15])
        if edges > 16 or len(rest) != 16 + 2 * edges:
            fail(f"{where}: input record says {edges} edges but has {len(rest) - 16} fields")
        for i in range(edges):
            number(rest[16 + 2 * i], where)
            flag(rest[17 + 2 * i], where)
    elif kind == "E":
        if len(rest) != 6 or rest[0] not in EVENT_KINDS:
            fail(f"{where}: event record {rest!r}")
        for token in rest[1:]:
            number(token, where)
    elif kind == "B":
        if len(rest) != 3:
            fail(f"{where}: base record {rest!r}")
    elif kind == "A":
        if len(rest) != 14:
            fail(f"{where}: arm record with {len(rest)} fields")
    elif kind == "P":
        if len(rest) != 11:
            fail(f"{where}: statistics record with {len(rest)} fields")
    elif kind == "F":
        if len(rest) < 2 or rest[0] not in DEVICES:
            fail(f"{where}: fault record {rest!r}")
    for token in rest if kind in "BAP" else []:
        number(token, where)
    return kind, rest


def check_devices(devices, lines):
    """A completed run names what it talked to: the base (SYNC2 and CONFIG), the arm's eight
    servos with model and firmware, the sensor; events.log carries the same as a note."""
    if not isinstance(devices, dict):
        fail("summary.json has no 'devices'")
    base = devices.get("base", {})
    for key in ("name", "class", "subclass"):
        if not base.get(key):
            fail(f"summary devices.base.{key} is empty")
    if base.get("config_received") is not True or not base.get("serial_number"):
        fail(f"the base's CONFIG packet is not in the summary: {base!r}")
    if base.get("limits_as_configured") is not True:
        fail(f"the controller does not report the configured limits: {base.get('limits')!r}")
    servos = devices.get("servos", [])
    if [s.get("id") for s in servos] != list(range(8)) or \
            not all(s.get("model", 0) > 0 and "firmware" in s for s in servos):
        fail(f"summary does not list servos 0..7 with model and firmware: {servos!r}")
    if not devices.get("sensor"):
        fail("summary does not name the sensor source")
    if not any(line.startswith("N 0 0 devices: base ") for line in lines):
        fail("events.log has no 'devices:' note")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("folder")
    parser.add_argument("--method", required=True)
    parser.add_argument("--completed", action="store_true")
    parser.add_argument("--stopped", action="store_true")
    parser.add_argument("--min-intercepted", type=int, default=0)
    args = parser.parse_args()

    log_path = os.path.join(args.folder, "events.log")
    if not os.path.isfile(log_path):
        fail(f"{log_path} is missing")
    if not os.path.isfile(os.path.join(args.folder, "config.toml")):
        fail(f"{args.folder}/config.toml is missing")
    with open(log_path, "rb") as f:
        data = f.read()
    if not data.endswith(b"\n"):
        fail("events.log ends inside a line (a torn record)")
    lines = data.decode("ascii").split("\n")[:-1]
    if not lines or not lines[0].startswith("N 0 0 fidseek ") or \
            f"run log v2: method {args.method} " not in lines[0]:
        fail(f"events.log header does not name method {args.method}: {lines[:1]!r}")
    intercepted = 0
    last = None
    faults = []
    for n, line in enumerate(lines, start=1):
        kind, rest = check_line(n, line)
        last = kind
        if kind == "E" and rest[0] == "intercepted":
            intercepted += 1
        if kind == "F":
            faults.append(" ".join(rest))

    summary_path = os.path.join(args.folder, "summary.json")
    summary = None
    if os.path.isfile(summary_path):
        with open(summary_path) as f:
            summary = json.load(f)
    if args.completed:
        if summary is None:
            fail("summary.json is missing")
        if summary.get("completed") is not True:
            fail(f"summary says not completed: {summary.get('outcome')} {summary.get('reason')}")
        if faults:
            fail(f"a completed run logged faults: {faults}")
        check_devices(summary.get("devices"), lines)
    if args.stopped and summary is not None and summary.get("completed") is not False:
        fail("a run stopped from outside has a summary that says completed")
    if summary is not None:
        if summary.get("method") != args.method:
            fail(f"summary names method {summary.get('method')!r}, expected {args.method!r}")
        if summary.get("intercepted") != intercepted:
            fail(f"summary says {summary.get('intercepted')} intercepted, the log has "
                 f"{intercepted} 'intercepted' events")
        if len(summary.get("fiducials", [])) != 3:
            fail("summary does not list the scenario's 3 fiducials")
    if intercepted < args.min_intercepted:
        fail(f"{intercepted} fiducials intercepted, expected at least {args.min_intercepted}")
    print(f"method={args.method} intercepted={intercepted} records={len(lines)} last={last} "
          f"summary={'yes' if summary is not None else 'no'} faults={len(faults)}")


if __name__ == "__main__":
    main()
