#!/usr/bin/env python3
"""The run-log checker reads input records by the same grammar as the firmware's reader.

usage: check_run_log_grammar.py LINES_FILE

LINES_FILE is tests/data/run_log_grammar.txt: '+ RECORD | why' must pass check_line, '- RECORD |
why' must fail it (tests/firmware/run_record_grammar_test.cpp holds parse_inputs to the same
file). Exit 1 naming every line on which the checker disagrees.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import check_run_log  # noqa: E402


def accepted(record):
    try:
        check_run_log.check_line(1, record)
    except SystemExit:
        return False
    return True


def main():
    disagreements = []
    total = 0
    with open(sys.argv[1], encoding="ascii") as f:
        for n, raw in enumerate(f, start=1):
            if raw.startswith("#"):
                continue
            mark, rest = raw[0], raw[2:].rstrip("\n")
            record = rest[:rest.rindex(" | ")]
            total += 1
            if accepted(record) != (mark == "+"):
                disagreements.append(f"line {n}: expected {'accept' if mark == '+' else 'reject'}: {raw.strip()}")
    for d in disagreements:
        print(d, file=sys.stderr)
    print(f"check_run_log_grammar: {total - len(disagreements)} of {total} records as expected")
    return 1 if disagreements else 0


if __name__ == "__main__":
    sys.exit(main())
