#!/usr/bin/env python3
"""A pseudo-terminal man-in-the-middle between fidseek and one of fidseek-sim's device ptys.

    proxy = PtyFaultProxy(device="/tmp/x/pioneer", link="/tmp/x/p-pioneer", seed=1)
    proxy.start()                 # fidseek opens /tmp/x/p-pioneer instead of the device
    proxy.inject(Fault("garbage", 1.0))
    proxy.stop()

It opens the simulator's pty (raw), makes a pty of its own (raw) whose slave path it links at
`link`, and relays bytes both ways on a thread. One fault at a time, for `duration_s`, starting
when inject() is called (the onset, time.monotonic(), is returned):

  garbage   a burst of 32 random bytes every 100 ms towards the firmware, the relayed bytes
            untouched (a noisy line)
  drop      each byte towards the firmware lost with probability `share` (10 %)
  delay     every byte towards the firmware held for `delay_s` (300 ms) more than it would be
  pause     nothing relayed in either direction (a cable pulled, a device that hangs)

Faults act on the device-to-firmware direction (replies, SIPs): that is where the firmware's
decoders and timeouts must cope; `pause` stops both. Randomness from a seeded generator: one
seed, one sequence of dropped and injected bytes.
"""
import os
import random
import select
import termios
import threading
import time
import tty
from collections import deque
from dataclasses import dataclass


@dataclass
class Fault:
    kind: str          # garbage | drop | delay | pause
    duration_s: float
    share: float = 0.10
    delay_s: float = 0.30


def _raw(fd):
    tty.setraw(fd, termios.TCSANOW)
    attrs = termios.tcgetattr(fd)
    attrs[3] &= ~termios.ECHO
    termios.tcsetattr(fd, termios.TCSANOW, attrs)


class PtyFaultProxy:
    def __init__(self, device, link, seed=1):
        self.device_path = device
        self.link = link
        self.rng = random.Random(seed)
        self.fault = None
        self.onset = None
        self.lock = threading.Lock()
        self.running = False
        self.thread = None
        self.held = deque()  # (release time, bytes) towards the firmware
        self.counts = {"to_firmware": 0, "to_device": 0, "dropped": 0, "injected": 0}

    def start(self):
        self.device = os.open(self.device_path, os.O_RDWR | os.O_NOCTTY | os.O_NONBLOCK)
        _raw(self.device)
        self.master, self.slave = os.openpty()
        _raw(self.slave)
        os.set_blocking(self.master, False)
        if os.path.lexists(self.link):
            os.unlink(self.link)
        os.symlink(os.ttyname(self.slave), self.link)
        self.running = True
        self.thread = threading.Thread(target=self._relay, daemon=True)
        self.thread.start()

    def inject(self, fault):
        with self.lock:
            self.fault = fault
            self.onset = time.monotonic()
            return self.onset

    def stop(self):
        self.running = False
        if self.thread:
            self.thread.join(2)
        for fd in (self.device, self.master, self.slave):
            try:
                os.close(fd)
            except OSError:
                pass

    def _active(self, now):
        with self.lock:
            f = self.fault
            if f is not None and now - self.onset > f.duration_s:
                self.fault = None
                f = None
            return f

    @staticmethod
    def _write(fd, data):
        try:
            os.write(fd, data)
        except (BlockingIOError, OSError):
            pass  # the other side is gone or full: a real line loses bytes too

    def _to_firmware(self, data, fault, now):
        if fault is not None and fault.kind == "drop":
            kept = bytes(b for b in data if self.rng.random() >= fault.share)
            self.counts["dropped"] += len(data) - len(kept)
            data = kept
        if fault is not None and fault.kind == "delay":
            self.held.append((now + fault.delay_s, data))
            return
        if self.held:  # keep order behind bytes still held from a delay
            self.held.append((now, data))
            return
        self.counts["to_firmware"] += len(data)
        self._write(self.master, data)

    def _relay(self):
        next_burst = 0.0
        while self.running:
            now = time.monotonic()
            fault = self._active(now)
            while self.held and self.held[0][0] <= now:
                data = self.held.popleft()[1]
                self.counts["to_firmware"] += len(data)
                self._write(self.master, data)
            if fault is not None and fault.kind == "garbage" and now >= next_burst:
                burst = bytes(self.rng.randrange(256) for _ in range(32))
                self.counts["injected"] += len(burst)
                self._write(self.master, burst)
                next_burst = now + 0.1
            try:
                ready, _, _ = select.select([self.device, self.master], [], [], 0.002)
            except (OSError, ValueError):
                return
            paused = fault is not None and fault.kind == "pause"
            for fd in ready:
                try:
                    data = os.read(fd, 4096)
                except (BlockingIOError, OSError):
                    data = b""
                if not data or paused:
                    continue  # a paused link swallows what arrives
                if fd == self.device:
                    self._to_firmware(data, fault, now)
                else:
                    self.counts["to_device"] += len(data)
                    self._write(self.device, data)
            if not ready:
                time.sleep(0)
