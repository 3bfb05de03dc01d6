#!/usr/bin/env python3
"""Fault injection on the firmware's device links, with each fault's expected outcome asserted.

    fault_injection_e2e.py [--full] [--repeat N]      (env: FIDSEEK, FIDSEEK_SIM, SCENARIO, CONFIG)

Per case: a fresh `fidseek-sim serve --world`, a PtyFaultProxy (pty_fault_proxy.py) on the
Pioneer and on the Dynamixel pty, `fidseek --headless --run` pointed at the proxies. One second
after the mission's run_started event, one fault on one link. Expected outcomes:

  resync     the link's decoder throws the bad bytes away and the run goes on: no device fault
             while the fault lasts nor for RESYNC_WATCH_S after it (then the run is stopped with
             SIGTERM; with --full it must instead run to completion)
  stop DEV   a named safe stop: outcome device-fault, the F record names DEV, and it is written
             within the stated bound of the fault's onset
  resync|DEV either (garbage on the Dynamixel line: a burst that lands in a reply on every one of
             the three attempts fails the BULK_READ; one that misses resyncs), the stop within
             the bound of the burst that caused it, i.e. of the fault's end

The bounds come from the configuration (tests/e2e/short.fidseek.toml) and the drivers:
  base: no SIP for more than link_timeout_s = 0.5 s is a lost link (pioneer_client.hpp); the
        last SIP before the onset is at most 0.1 s old, so the stop is due 0.4-0.5 s after it,
        plus a cycle: bound 0.5 s + 0.25 s margin for this shared VM's pauses = 0.75 s.
  arm:  a BULK_READ fails after (retries + 1) x reply_timeout_ms = 3 x 50 ms = 0.15 s, plus a
        cycle: bound 0.15 s + 0.25 s margin = 0.4 s.
The simulator and the proxies stand in for the robot's hardware, which no load on the onboard
computer slows down: where the system allows it they run at SCHED_FIFO 70 (below the firmware's
loop at 80), so this VM's load does not turn into device faults the firmware did not cause.
Every case's run folder must also pass check_run_log.py (complete lines, a header, a summary that
does not claim completion). Prints the fault table (fault, link, outcome, time to stop) at the
end. Exit 0 when every case met its expectation.
"""
import argparse
import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from pty_fault_proxy import Fault, PtyFaultProxy  # noqa: E402

E2E_DIR = os.path.dirname(os.path.abspath(__file__))
RESYNC_WATCH_S = 1.5
BOUND_S = {"base": 0.75, "arm": 0.40}

# (fault, link, expected): expected is "resync" or the device that must stop the run.
CASES = [
    (Fault("garbage", 1.0), "pioneer", "resync"),
    (Fault("drop", 2.0, share=0.10), "pioneer", "base"),
    (Fault("delay", 1.0, delay_s=0.30), "pioneer", "resync"),
    (Fault("pause", 1.0), "pioneer", "base"),
    (Fault("garbage", 1.0), "cyton", "resync|arm"),
    (Fault("drop", 1.0, share=0.10), "cyton", "arm"),
    (Fault("delay", 1.0, delay_s=0.30), "cyton", "arm"),
    (Fault("pause", 1.0), "cyton", "arm"),
]


def hardware_priority():
    """SCHED_FIFO 70 for this process (the proxies' threads inherit it) and the prefix that
    gives it to the simulator; nothing where the system refuses it."""
    try:
        os.sched_setscheduler(0, os.SCHED_FIFO, os.sched_param(70))
        return ["chrt", "-f", "70"]
    except (OSError, AttributeError):
        return []


def describe(fault):
    if fault.kind == "drop":
        return f"drop {fault.share:.0%} of bytes for {fault.duration_s:g} s"
    if fault.kind == "delay":
        return f"delay {fault.delay_s * 1e3:.0f} ms for {fault.duration_s:g} s"
    if fault.kind == "garbage":
        return f"garbage 32 B / 100 ms for {fault.duration_s:g} s"
    return f"pause {fault.duration_s:g} s"


def wait_for(predicate, timeout_s, step=0.02):
    end = time.monotonic() + timeout_s
    while time.monotonic() < end:
        if predicate():
            return True
        time.sleep(step)
    return False


def events_path(log_dir):
    if not os.path.isdir(log_dir):
        return None
    for name in os.listdir(log_dir):
        path = os.path.join(log_dir, name, "events.log")
        if os.path.isfile(path):
            return path
    return None


def read_lines(path):
    try:
        with open(path, "rb") as f:
            return f.read().decode("ascii", "replace").split("\n")
    except OSError:
        return []


def device_faults(path):
    return [line for line in read_lines(path) if line.startswith("F ")
            and line.split(" ")[3] in ("base", "arm", "sensor")]


class Case:
    def __init__(self, work, index, fault, link, expected, full):
        self.dir = os.path.join(work, f"case{index}")
        self.fault, self.link, self.expected, self.full = fault, link, expected, full
        self.outcome = "?"
        self.stop_time = None
        self.error = None

    def run(self, env, prefix):
        os.makedirs(self.dir)
        d = self.dir
        serve_out = open(d + ".serve.out", "w")
        serve = subprocess.Popen(prefix + [env["FIDSEEK_SIM"], "serve", "--world", "--scenario",
                                  env["SCENARIO"], "--link-dir", d], stdout=serve_out,
                                 stderr=open(d + ".serve.err", "w"))
        proxies = {}
        fidseek = None
        try:
            if not wait_for(lambda: os.path.exists(os.path.join(d, "sensor.sock")) and
                            '"pioneer"' in open(d + ".serve.out").read(), 10):
                raise RuntimeError("serve did not come up")
            for k, name in enumerate(("pioneer", "cyton")):
                proxies[name] = PtyFaultProxy(os.path.join(d, name), os.path.join(d, "p-" + name),
                                              seed=1 + k)
                proxies[name].start()
            log_dir = os.path.join(d, "logs")
            summary_path = d + ".summary.json"
            fidseek = subprocess.Popen(
                [env["FIDSEEK"], "--headless", "--run", "--config", env["CONFIG"],
                 "--pioneer-port", os.path.join(d, "p-pioneer"),
                 "--cyton-port", os.path.join(d, "p-cyton"),
                 "--sensor-socket", os.path.join(d, "sensor.sock"), "--log-dir", log_dir,
                 "--speed", "3"], stdout=open(summary_path, "w"),
                stderr=open(d + ".fidseek.err", "w"))
            started = wait_for(lambda: fidseek.poll() is not None or (
                events_path(log_dir) is not None and any(
                    " run_started " in line for line in read_lines(events_path(log_dir)))), 50)
            if fidseek.poll() is not None:  # start-up failed: not the fault under test
                raise RuntimeError("the run stopped before the fault: " + summary_text(summary_path))
            if not started:
                raise RuntimeError("no run_started event within 50 s (start-up allows 3 x 15 s)")
            time.sleep(1.0)
            events = events_path(log_dir)
            if fidseek.poll() is not None or device_faults(events):
                raise RuntimeError("the run stopped before the fault: " + summary_text(summary_path))
            onset = proxies[self.link].inject(self.fault)
            if self.expected.startswith("resync"):
                watch = self.fault.duration_s + RESYNC_WATCH_S
                wait_for(lambda: fidseek.poll() is not None or bool(device_faults(events)), watch,
                         step=0.005)
                if device_faults(events):
                    self.stop_time = time.monotonic() - onset
                if fidseek.poll() is None and not self.full:
                    fidseek.send_signal(signal.SIGTERM)
                fidseek.wait(120)
            else:
                seen = wait_for(lambda: bool(device_faults(events)), self.fault.duration_s + 3,
                                step=0.005)
                if seen:
                    self.stop_time = time.monotonic() - onset
                fidseek.wait(30)
            summary = json.load(open(summary_path))
            self.outcome = summary["outcome"]
            faults = device_faults(events)
            self.check(summary, faults)
            checked = subprocess.run([sys.executable, os.path.join(E2E_DIR, "check_run_log.py"),
                                      os.path.dirname(events), "--method", "stochastic"] +
                                     (["--completed"] if self.outcome == "finished" else
                                      ["--stopped"]), capture_output=True, text=True)
            if checked.returncode != 0:
                self.fail("run log: " + checked.stderr.strip())
            if faults:
                words = [w for w in faults[0].split(" ")[4:] if "/" not in w and w != "on"]
                self.outcome += f" ({faults[0].split(' ')[3]}: " + " ".join(words)[:50] + ")"
        except (RuntimeError, OSError, ValueError, subprocess.TimeoutExpired) as e:
            self.fail(str(e))
        finally:
            for process in (fidseek, serve):
                if process is not None and process.poll() is None:
                    process.send_signal(signal.SIGTERM)
                    try:
                        process.wait(5)
                    except subprocess.TimeoutExpired:
                        process.kill()
            for proxy in proxies.values():
                proxy.stop()

    def check(self, summary, faults):
        outcome = summary["outcome"]
        if self.expected.startswith("resync|") and outcome == "device-fault":
            device = self.expected.split("|")[1]
            bound = self.fault.duration_s + BOUND_S[device]
            if faults[0].split(" ")[3] != device or self.stop_time is None or \
                    self.stop_time > bound:
                self.fail(f"expected a resync or a stop by the {device} within {bound} s, got "
                          f"{faults[:1]} after {self.stop_time} s")
            return
        if self.expected.startswith("resync"):
            ok = ("finished",) if self.full else ("finished", "signalled")
            if outcome not in ok or faults:
                self.fail(f"expected a resync and the run going on, got {outcome}: {faults[:1]}")
            return
        if outcome != "device-fault":
            self.fail(f"expected a safe stop by the {self.expected}, got {outcome}")
        elif not faults or faults[0].split(" ")[3] != self.expected:
            self.fail(f"expected the {self.expected} named in the F record, got {faults[:1]}")
        elif self.stop_time is None or self.stop_time > BOUND_S[self.expected]:
            self.fail(f"stopped {self.stop_time} s after the onset, bound "
                      f"{BOUND_S[self.expected]} s")

    def fail(self, message):
        if self.error is None:
            self.error = message

    def host_paused(self):
        """The run was ended by this VM pausing the processes, not by the fault."""
        return self.outcome.startswith("loop-stalled") or "control loop stalled" in self.outcome


def summary_text(path):
    try:
        return open(path).read().strip()[:300]
    except OSError:
        return "(no summary)"


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--full", action="store_true",
                        help="resync cases must run to completion (long form)")
    parser.add_argument("--repeat", type=int, default=1)
    parser.add_argument("--only", help="KIND:LINK, e.g. garbage:cyton")
    args = parser.parse_args()
    env = {k: os.environ[k] for k in ("FIDSEEK", "FIDSEEK_SIM", "SCENARIO", "CONFIG")}
    work = tempfile.mkdtemp(prefix="fidseek-faults-inject.")
    prefix = hardware_priority()
    print(f"fault_injection: simulator and proxies at "
          f"{'SCHED_FIFO 70' if prefix else 'normal priority (SCHED_FIFO refused)'}", flush=True)
    rows = []
    failed = 0
    try:
        index = 0
        for _ in range(args.repeat):
            for fault, link, expected in CASES:
                if args.only and args.only != f"{fault.kind}:{link}":
                    continue
                for attempt in (1, 2, 3):
                    index += 1
                    case = Case(work, index, fault, link, expected, args.full)
                    case.run(env, prefix)
                    if case.error and (case.host_paused() or
                                       "stopped before the fault" in case.error) and attempt < 3:
                        print(f"fault_injection: {describe(fault)} on {link}: not the fault "
                              f"under test ({case.error[:160]}); again", flush=True)
                        continue
                    break
                device = expected.split("|")[-1]
                if expected == "resync":
                    want = "resync"
                elif expected.startswith("resync|"):
                    want = f"resync, or stop {device} <= {fault.duration_s + BOUND_S[device]:.2f} s"
                else:
                    want = f"stop {device} <= {BOUND_S[device]:.2f} s"
                took = f"{case.stop_time:.3f} s" if case.stop_time is not None else "-"
                rows.append((describe(fault), link, want, case.outcome, took,
                             "ok" if case.error is None else "FAIL: " + case.error))
                failed += case.error is not None
                print(f"fault_injection: {describe(fault)} on {link}: {case.outcome}, "
                      f"stop after {took}: {'ok' if case.error is None else case.error}",
                      flush=True)
    finally:
        if os.environ.get("KEEP_WORK") != "1":
            shutil.rmtree(work, ignore_errors=True)
    print("\n| fault | link | expected | outcome | time to stop | result |")
    print("|---|---|---|---|---|---|")
    for row in rows:
        print("| " + " | ".join(row) + " |")
    print(f"\nfault_injection: {len(rows) - failed} of {len(rows)} cases as expected")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
