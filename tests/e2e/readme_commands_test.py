#!/usr/bin/env python3
"""Runs the commands of the top-level README.md as written, on the built tree.

usage: readme_commands_test.py SOURCE_DIR BUILD_DIR [--list] [--long]

Every shell command of the README (its indented code blocks and its ```sh fences; a block
fenced without a language is a screen, not commands) is one of:
  - run: `source toolchain/path.sh BUILD_DIR` first, as the README says, then the command in
    bash, from a scratch folder that links the tree's simulation/, tests/, firmware/ and
    toolchain/ (so relative paths resolve and outputs land in the scratch folder); /tmp/ in a
    command becomes the scratch folder's tmp/ so that parallel runs do not share /tmp/robot.
    It must exit 0 within its time limit;
  - served: a server the README starts (`fidseek-sim serve`): started the same way, it must
    print its device paths as JSON within 10 s, then stop with exit 0 on SIGTERM;
  - long, in LONG below: commands this host can run but that take seconds to minutes; --long
    runs them too (and prints each one's time), the ctest run leaves them out;
  - excluded, with the reason, in EXCLUDED below: runs with their own tests (the quick start,
    the builds, the SIL mission, the tmux console), commands for the robot or a root shell,
    and placeholders.
A README command that is in none of these lists is run, so a new command is tested by default;
an exclusion that no longer matches a README command fails the test (the list stays honest).
--list prints each command with its class and runs nothing.
"""
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

RUN_TIMEOUT_S = 60
# A long command (--long) may take its stated minutes: the paper and tilt studies take ~10.
LONG_TIMEOUT_S = 1800

# Long commands this host can run: left out of the ctest run (its time is CI's), run and timed
# with --long. Figures: this 2-core VM, loaded by other builds.
LONG = {
    "fidseek-sim sweep --speeds 1 2 3 --repetitions 20": "long: 120 missions, 7.5 s",
    "fidseek-sim sweep --no-compensation": "long: the scenario's full sweep, 22 s",
    "fidseek-sim --scenario simulation/scenarios/worn.toml sweep": "long: a full sweep, 24 s",
    "fidseek-sim sweep --sampling posterior": "long: a full sweep, 12 s",
    "fidseek-sim paper --output out/paper": "long: the same experiment as toolchain/main.sh (~10 min; 12.3 min on a loaded VM)",
    "fidseek-sim ladder --repetitions 10": "long: 5 difficulties x 4 methods x 9 speeds x 10",
    "fidseek-sim tilt --output out/tilt": "long: 6 methods x 9 speeds x (30 + 5 rungs x 10), 2 x 9 x 30 surveyed, ~10 min",
    "seq 4 | xargs -P 2 -I K fidseek-sim sweep --shard K/4 --threads 1":
        "long: the scenario's full sweep in 4 shards, 360 missions, 6.3 s",
    "fidseek-sim merge sweep-shard-*-of-4.runs":
        "long: needs the 4 shards of the line above (0.02 s itself)",
}
# The commands not run here at all, as they appear in the README (comments stripped), and why.
EXCLUDED = {
    "toolchain/main.sh": "long: the quick start's main job (2160 missions in ~22 s, then the 6DOF study's 4860, ~11 min)",
    "toolchain/test.sh": "long: the quick start's whole suite in four configurations",
    "fidseek-sim --scenario simulation/scenarios/paper.toml ...": "a placeholder ('...')",
    "fidseek --headless --run --config tests/e2e/short.fidseek.toml --pioneer-port /tmp/robot/pioneer "
    "--cyton-port /tmp/robot/cyton --sensor-socket /tmp/robot/sensor.sock --log-dir /tmp/runs":
        "long: a real-time SIL mission (~15 s); ctest e2e_mission runs it",
    "fidseek-sim report /tmp/runs/<run folder>": "a placeholder (<run folder>); ctest e2e_report",
    "fidseek-sim report /tmp/runs/*-*/ --output out/session": "needs SIL runs; ctest e2e_report",
    "toolchain/install-deps.sh": "root: installs Debian packages",
    "cmake --preset host-release && cmake --build --preset host-release && ctest --preset "
    "host-release": "long: the whole host build and suite (this test runs inside it)",
    "cmake --preset host-debug": "configures a second build folder (long to build)",
    "cmake --preset cross-aarch64 && cmake --build --preset cross-aarch64 && ctest --preset "
    "cross-aarch64": "long: the cross build, under qemu",
    "cmake --preset cross-armhf  && cmake --build --preset cross-armhf  && ctest --preset "
    "cross-armhf": "long: the cross build, under qemu",
    "toolchain/fuzz.sh firmware_config 600": "long: 10 minutes of fuzzing",
    "cmake --preset cross-aarch64 && cmake --build --preset cross-aarch64": "long: cross build",
    "ctest --preset cross-aarch64": "long: the cross tests under qemu",
    "cmake --install build/cross-aarch64 --prefix /tmp/stage":
        "needs the cross build; ctest deploy_* installs and checks the same tree",
    "tar -C /tmp/stage -czf /tmp/fidseek.tar.gz . && scp /tmp/fidseek.tar.gz robot:/tmp/":
        "the robot (ssh)",
    "ssh robot": "the robot",
    "fidseek --check-config /usr/local/etc/fidseek/fidseek.toml": "the robot's installed file",
    'tmux new -x 80 -y 24 "fidseek --config firmware/fidseek.sim.toml --pioneer-port /tmp/robot/pioneer '
    '--cyton-port /tmp/robot/cyton --sensor-socket /tmp/robot/sensor.sock --log-dir /tmp/runs '
    '2>/tmp/fidseek.err"': "interactive (tmux); ctest e2e_console, e2e_console_latch, "
                           "e2e_console_recovery",
}
# Prefixes of commands for the robot or a root shell (sudo, udev), not this host.
EXCLUDED_PREFIXES = {
    "sudo ": "the robot, as root",
    "sudoedit ": "the robot, as root",
    "udevadm ": "the robot's adapters",
    "ls -l /dev/fidseek-pioneer": "the robot's adapters",
}
SERVER = re.compile(r"^fidseek-sim serve\b")


def readme_commands(text):
    """The README's shell commands, each with backslash continuations joined."""
    commands = []
    lines = text.splitlines()
    fence = None  # None outside a fence, else whether its block holds commands
    block = []

    def flush():
        joined = ""
        for line in block:
            joined += line.strip() if not joined else " " + line.strip()
            if joined.endswith("\\"):
                joined = joined[:-1].rstrip()
                continue
            if joined and not joined.startswith("#"):
                commands.append(joined)
            joined = ""
        block.clear()

    previous_blank = True
    for line in lines:
        if line.startswith("```"):
            if fence is None:
                fence = line[3:].strip() in ("sh", "bash", "shell", "console")
            else:
                flush()
                fence = None
            continue
        if fence is not None:
            if fence:
                block.append(line)
            continue
        if line.startswith("    ") and (previous_blank or block):
            block.append(line)
        elif line.strip() == "" and block:
            block.append(line)
        else:
            flush()
        previous_blank = line.strip() == ""
    flush()
    return [c for c in commands if c]


def without_comment(command):
    return re.sub(r"\s+#\s.*$", "", command).strip()


def classify(command, run_long):
    plain = without_comment(command)
    if plain in LONG and not run_long:
        return "excluded", LONG[plain] + " (--long runs it)"
    if plain in EXCLUDED:
        return "excluded", EXCLUDED[plain]
    for prefix, reason in EXCLUDED_PREFIXES.items():
        if plain.startswith(prefix):
            return "excluded", reason
    if SERVER.match(plain):
        return "served", ""
    return "run", ""


def scratch_tree(source, scratch):
    for name in ("simulation", "tests", "firmware", "toolchain"):
        os.symlink(os.path.join(source, name), os.path.join(scratch, name))
    os.makedirs(os.path.join(scratch, "tmp"))


def shell(command, build, scratch):
    local = command.replace("/tmp/", scratch + "/tmp/")
    return ["bash", "-c", 'set -e; source toolchain/path.sh "$0" >/dev/null; ' + local, build]


def run_one(command, build, scratch):
    started = time.monotonic()
    limit = LONG_TIMEOUT_S if without_comment(command) in LONG else RUN_TIMEOUT_S
    try:
        done = subprocess.run(shell(command, build, scratch), cwd=scratch, capture_output=True,
                              text=True, timeout=limit)
    except subprocess.TimeoutExpired:
        return False, time.monotonic() - started, f"did not finish within {limit} s"
    elapsed = time.monotonic() - started
    if done.returncode != 0:
        return False, elapsed, f"exit {done.returncode}: {done.stderr.strip()[-600:]}"
    return True, elapsed, ""


def serve_one(command, build, scratch):
    started = time.monotonic()
    plain = without_comment(command).rstrip("&").strip()
    process = subprocess.Popen(shell("exec " + plain, build, scratch), cwd=scratch,
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        line = ""
        deadline = time.monotonic() + 10
        while time.monotonic() < deadline and not line:
            line = process.stdout.readline()
            if process.poll() is not None and not line:
                break
        try:
            ports = json.loads(line)
        except ValueError:
            ports = {}
        if "pioneer" not in ports:
            process.kill()
            return False, time.monotonic() - started, \
                f"no device paths on stdout: {line!r} {process.stderr.read()[-600:]}"
        for key in ("pioneer", "cyton", "sensor"):
            if not os.path.exists(ports[key]):
                process.kill()
                return False, time.monotonic() - started, f"{key} {ports[key]} does not exist"
        process.terminate()
        code = process.wait(timeout=10)
        if code != 0:
            return False, time.monotonic() - started, f"exit {code} on SIGTERM"
        return True, time.monotonic() - started, ""
    finally:
        if process.poll() is None:
            process.kill()
            process.wait()


def main():
    source, build = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    with open(os.path.join(source, "README.md"), encoding="utf-8") as f:
        commands = readme_commands(f.read())
    classes = [(c, *classify(c, "--long" in sys.argv)) for c in commands]
    if "--list" in sys.argv:
        for command, kind, reason in classes:
            print(f"{kind:8} {without_comment(command)}" + (f"   [{reason}]" if reason else ""))
        return 0
    failures = []
    plain_commands = {without_comment(c) for c in commands}
    for stale in sorted((set(EXCLUDED) | set(LONG)) - plain_commands):
        failures.append(f"EXCLUDED lists a command the README no longer has: {stale}")
    scratch = tempfile.mkdtemp(prefix="fidseek-readme.")
    try:
        scratch_tree(source, scratch)
        ran = 0
        for command, kind, reason in classes:
            if kind == "excluded":
                print(f"readme: excluded {without_comment(command)}  ({reason})")
                continue
            ok, elapsed, why = (serve_one if kind == "served" else run_one)(command, build, scratch)
            ran += 1
            print(f"readme: {'ok  ' if ok else 'FAIL'} {elapsed:5.1f} s  {without_comment(command)}")
            if not ok:
                failures.append(f"{without_comment(command)}: {why}")
        print(f"readme: {ran} commands run, {len(classes) - ran} excluded")
    finally:
        shutil.rmtree(scratch, ignore_errors=True)
    for failure in failures:
        print("FAIL: " + failure, file=sys.stderr)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
