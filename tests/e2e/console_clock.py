#!/usr/bin/env python3
"""Watches the console in tmux during a run, no key pressed, and says whether it keeps up.

usage: console_clock.py TMUX_SOCKET SECONDS

Captures the pane as fast as tmux answers for SECONDS of wall time (time.monotonic) and reads
the header's "run t X s" (mission time, 0.1 s resolution) and the fiducial table's rows. A
screen that keeps redrawing shows run t advancing with the wall clock: the lag
(wall - run t) stays constant up to the redraw period (0.1 s) plus the display's 0.1 s
rounding; a frozen screen makes the lag grow by however long it is frozen. Prints one JSON
object: samples, distinct run t values, lag_spread_s (max - min lag), longest_still_s (the
longest wall time one run t value stayed on screen), table_states (distinct table contents).
"""
import json
import re
import subprocess
import sys
import time

RUN_T = re.compile(r"run t ([0-9]+\.[0-9]) s")
ROW = re.compile(r"^ +[0-9]+ +[0-9.]+ +[0-9.]+ [a-z]+ .*$", re.M)


def main():
    socket, seconds = sys.argv[1], float(sys.argv[2])
    samples = []
    tables = set()
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        text = subprocess.run(["tmux", "-S", socket, "capture-pane", "-p", "-t", "fidseek"],
                              capture_output=True, text=True, check=True).stdout
        now = time.monotonic()
        match = RUN_T.search(text)
        if match:
            samples.append((now, float(match.group(1))))
        tables.add("\n".join(row[:40] for row in ROW.findall(text)))
        time.sleep(0.02)
    lags = [wall - shown for wall, shown in samples]
    longest = 0.0
    since = None
    for k, (wall, shown) in enumerate(samples):
        if k == 0 or shown != samples[k - 1][1]:
            since = wall
        longest = max(longest, wall - since)
    print(json.dumps({
        "samples": len(samples),
        "distinct": len({shown for _, shown in samples}),
        "lag_spread_s": round(max(lags) - min(lags), 3) if lags else None,
        "longest_still_s": round(longest, 3),
        "table_states": len(tables),
    }))


if __name__ == "__main__":
    main()
