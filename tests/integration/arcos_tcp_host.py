#!/usr/bin/env python3
"""An ARCOS host that knows nothing of fidseek's code, written from the Pioneer 3 Operations
Manual (ARCOS chapter: packet framing and checksum, the SYNC0-2 / OPEN handshake, the command
table, the standard SIP and the CONFIGpac table; summarised in reference/pioneer-arcos.md). Like an
ARIA program with no arguments, it looks for the robot on TCP 127.0.0.1:8101 (the MobileSim
convention).

usage: arcos_tcp_host.py FIDSEEK_SIM
Starts `FIDSEEK_SIM serve --tcp` (no port: the default), connects, syncs, reads CONFIG and checks
the P3-DX's fields, sends SETV 2200 and sees it capped at the controller's TransVelTop, then SETV
200 and VEL 500 and sees the wheels settle at 200 mm/s in the SIPs. Exit 0 on success, 77 when
port 8101 is taken on this machine (skipped), 1 with the reason otherwise.
"""
import json
import socket
import struct
import subprocess
import sys
import time

SKIP = 77


def fail(message):
    print(f"arcos_tcp_host: {message}", file=sys.stderr)
    sys.exit(1)


def checksum(body):
    """Manual: sum big-endian byte pairs into 16 bits; XOR an odd last byte into the low byte."""
    c = 0
    for i in range(0, len(body) - 1, 2):
        c = (c + (body[i] << 8 | body[i + 1])) & 0xFFFF
    if len(body) % 2:
        c ^= body[-1]
    return c


def packet(command, value=None):
    body = bytes([command])
    if value is not None:  # 0x3B positive int, 0x1B negative (magnitude), low byte first
        body += bytes([0x3B if value >= 0 else 0x1B]) + struct.pack("<H", abs(value))
    c = checksum(body)
    return bytes([0xFA, 0xFB, len(body) + 2]) + body + bytes([c >> 8, c & 0xFF])


class Host:
    def __init__(self, sock):
        self.sock = sock
        self.buffer = b""

    def send(self, command, value=None):
        self.sock.sendall(packet(command, value))

    def receive(self, timeout_s):
        """The next valid packet's body (type byte first), or None after timeout_s."""
        deadline = time.monotonic() + timeout_s
        while True:
            while len(self.buffer) >= 3:
                start = self.buffer.find(b"\xfa\xfb")
                if start < 0:
                    self.buffer = self.buffer[-1:]
                    break
                self.buffer = self.buffer[start:]
                if len(self.buffer) < 3:
                    break
                n = self.buffer[2]
                if len(self.buffer) < 3 + n:
                    break
                body, ck = self.buffer[3:1 + n], self.buffer[1 + n:3 + n]
                if n >= 3 and checksum(body) == (ck[0] << 8 | ck[1]):
                    self.buffer = self.buffer[3 + n:]
                    return body
                self.buffer = self.buffer[1:]  # resynchronise after a bad candidate
            left = deadline - time.monotonic()
            if left <= 0:
                return None
            self.sock.settimeout(left)
            try:
                data = self.sock.recv(4096)
            except socket.timeout:
                return None
            if not data:
                fail("the robot closed the connection")
            self.buffer += data

    def expect(self, wanted, timeout_s=2.0):
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline:
            body = self.receive(deadline - time.monotonic())
            if body is not None and body[0] == wanted:
                return body
        fail(f"no packet of type 0x{wanted:02x} within {timeout_s} s")


class Fields:
    """The CONFIGpac fields in the manual's order: strings NUL-terminated, ints little-endian."""

    def __init__(self, body):
        self.body, self.at = body, 1

    def string(self):
        end = self.body.index(0, self.at)
        text = self.body[self.at:end].decode("ascii")
        self.at = end + 1
        return text

    def byte(self):
        self.at += 1
        return self.body[self.at - 1]

    def int(self):
        self.at += 2
        return struct.unpack_from("<H", self.body, self.at - 2)[0]


def read_config(host):
    host.send(18)  # CONFIG
    f = Fields(host.expect(0x20))
    c = {"type": f.string(), "subtype": f.string(), "serial": f.string(), "4mots": f.byte(),
         "RotVelTop": f.int(), "TransVelTop": f.int(), "RotAccTop": f.int(),
         "TransAccTop": f.int(), "PwmMax": f.int(), "name": f.string(), "SipCycle": f.byte(),
         "HostBaud": f.byte(), "Aux1Baud": f.byte(), "Gripper": f.int(), "FrontSonar": f.int(),
         "RearSonar": f.byte(), "LowBattery": f.int(), "RevCount": f.int(), "Watchdog": f.int(),
         "P2MPacs": f.byte(), "StallVal": f.int(), "StallCount": f.int(), "JoyVel": f.int(),
         "JoyRVel": f.int(), "RotVelMax": f.int(), "TransVelMax": f.int()}
    return c


def wheel_speeds(host, seconds):
    """L VEL and R VEL (offsets 7 and 9 of the SIP, signed, mm/s) of the last SIP. PULSE every
    0.5 s keeps the controller's 2 s watchdog from stopping the base."""
    deadline = time.monotonic() + seconds
    last = None
    next_pulse = time.monotonic()
    while time.monotonic() < deadline:
        if time.monotonic() >= next_pulse:
            host.send(0)  # PULSE
            next_pulse += 0.5
        body = host.receive(min(0.1, max(0.0, deadline - time.monotonic())))
        if body is not None and 0x30 <= body[0] <= 0x34:
            last = struct.unpack_from("<hh", body, 7)
    if last is None:
        fail("no SIPs")
    return last


def main():
    sim = sys.argv[1]
    probe = socket.socket()
    probe.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)  # as serve binds it
    try:
        probe.bind(("127.0.0.1", 8101))
    except OSError:
        print("arcos_tcp_host: port 8101 is taken on this machine: skipped", file=sys.stderr)
        sys.exit(SKIP)
    probe.close()
    serve = subprocess.Popen([sim, "serve", "--tcp", "--duration", "60"],
                             stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    try:
        ports = json.loads(serve.stdout.readline())
        if ports.get("pioneer_tcp") != "127.0.0.1:8101":
            fail(f"serve does not announce 127.0.0.1:8101: {ports!r}")
        sock = socket.create_connection(("127.0.0.1", 8101), timeout=5)
        host = Host(sock)
        # Handshake: SYNC0, SYNC1, SYNC2 echoed; SYNC2 carries name, class, subclass.
        for sync in (0, 1):
            host.send(sync)
            host.expect(sync)
        host.send(2)
        names = host.expect(2)[1:].split(b"\0")
        if names[:3] != [b"Pioneer", b"Pioneer", b"p3dx-sh"]:
            fail(f"SYNC2 names {names!r}")
        host.send(1)      # OPEN
        host.send(4, 1)   # ENABLE 1
        config = read_config(host)
        expected = {"type": "Pioneer", "subtype": "p3dx-sh", "4mots": 0, "SipCycle": 100,
                    "FrontSonar": 1, "RearSonar": 1, "Watchdog": 2000}
        for key, value in expected.items():
            if config[key] != value:
                fail(f"CONFIG {key} = {config[key]!r}, a P3-DX reports {value!r}")
        if not config["serial"]:
            fail("CONFIG carries no serial number")
        top = config["TransVelTop"]
        # ARIA's connect: SETV 2200, SETRV 500. The controller caps them at its tops.
        host.send(6, 2200)
        host.send(10, 500)
        capped = read_config(host)
        if capped["TransVelMax"] != top or capped["RotVelMax"] != capped["RotVelTop"]:
            fail(f"SETV 2200 / SETRV 500 gave TransVelMax {capped['TransVelMax']} "
                 f"RotVelMax {capped['RotVelMax']}, expected the tops {top} / "
                 f"{capped['RotVelTop']}")
        # A VEL above the SETV limit is capped: SETV 200, VEL 500, the wheels run at 200 mm/s.
        host.send(6, 200)
        host.send(11, 500)
        left, right = wheel_speeds(host, 2.5)  # 200 mm/s at 300 mm/s^2: ~0.7 s
        if (left, right) != (200, 200):
            fail(f"after SETV 200 and VEL 500 the wheels run at {left} / {right} mm/s")
        host.send(29)  # STOP
        host.send(2)   # CLOSE
        sock.close()
        print(f"arcos_tcp_host: serial {config['serial']} TransVelTop {top} mm/s, SETV 2200 -> "
              f"{capped['TransVelMax']}, VEL 500 under SETV 200 -> {left}/{right} mm/s")
    finally:
        serve.terminate()
        serve.wait(timeout=10)


if __name__ == "__main__":
    main()
