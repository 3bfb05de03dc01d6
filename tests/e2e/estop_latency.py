#!/usr/bin/env python3
"""Presses the console's e-stop key in tmux and times the emulator's confirmation.

usage: estop_latency.py TMUX_SOCKET SERVE_STDERR

The base must be moving. Takes t0 on CLOCK_MONOTONIC (time.monotonic) right before
`tmux send-keys Space`, then follows fidseek-sim serve's status lines (their mono_s is
CLOCK_MONOTONIC too) for the first line with e_stop=on, motors=off and a zero setpoint (the
emulator holds the E_STOP) and the first after it with rest=yes (the world's base has braked).
While waiting it sleeps 1 ms at a time and keeps the longest gap it saw between wake-ups: a gap
over 50 ms means the host paused the processes during the measurement, which the caller reports
and measures again. Prints one JSON object: ack_s, rest_s (null if not seen in 2 s), max_gap_s.
"""
import json
import re
import subprocess
import sys
import time

BASE = re.compile(r"base mono_s=([0-9.]+) .*e_stop=(on|off) setpoint_v_m_s=([-0-9.]+) "
                  r"wheel_v_m_s=[-0-9.]+ rest=(yes|no)")


def main():
    socket, serve_err = sys.argv[1], sys.argv[2]
    with open(serve_err) as f:
        f.seek(0, 2)  # only lines after the key press count
        t0 = time.monotonic()
        subprocess.run(["tmux", "-S", socket, "send-keys", "Space"], check=True)
        ack = rest = None
        last = time.monotonic()
        max_gap = last - t0
        buffer = ""
        while time.monotonic() - t0 < 2.0 and rest is None:
            chunk = f.read()
            buffer += chunk
            *lines, buffer = buffer.split("\n")
            for line in lines:
                m = BASE.search(line)
                if not m:
                    continue
                mono, e_stop, setpoint, at_rest = float(m[1]), m[2], float(m[3]), m[4]
                if ack is None and e_stop == "on" and "motors=off" in line and setpoint == 0.0:
                    ack = mono - t0
                if ack is not None and at_rest == "yes":
                    rest = mono - t0
                    break
            time.sleep(0.001)
            now = time.monotonic()
            max_gap = max(max_gap, now - last)
            last = now
    print(json.dumps({"ack_s": ack, "rest_s": rest, "max_gap_s": max_gap}))


if __name__ == "__main__":
    main()
