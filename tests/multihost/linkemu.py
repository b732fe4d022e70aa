#!/usr/bin/env python3
"""A hub of emulated links for the multi-host test: netem without sch_netem.

Creates one TAP device per name given; the test moves each into a host's network namespace. Every
Ethernet frame that comes out of one TAP is sent to each of the others (a hub, so multicast works
as on a switch) after --delay ms, and each such copy is lost with probability --loss %: one
host-to-host path behaves like a link with tc netem's "delay D loss P". With --no-multicast,
frames to IPv4 multicast MAC addresses (01:00:5e:...) are dropped: discovery must do without.
A host is cut off by `ip link set DEV down` inside its namespace: its kernel stops sending, and
frames to it fail (EIO) and are dropped. Prints "ready" once the devices exist; runs until
SIGTERM. Python's standard library only (the kernel here has no sch_netem).
"""
import argparse
import fcntl
import heapq
import os
import random
import select
import signal
import struct
import sys
import time

TUNSETIFF = 0x400454CA
IFF_TAP = 0x0002
IFF_NO_PI = 0x1000


def open_tap(name):
    fd = os.open("/dev/net/tun", os.O_RDWR | os.O_NONBLOCK)
    fcntl.ioctl(fd, TUNSETIFF, struct.pack("16sH22x", name.encode(), IFF_TAP | IFF_NO_PI))
    return fd


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--delay", type=float, default=0.0, help="one-way delay of every frame (ms)")
    ap.add_argument("--loss", type=float, default=0.0, help="share of frames lost on each path (%%)")
    ap.add_argument("--no-multicast", action="store_true", help="drop IPv4 multicast frames")
    ap.add_argument("--seed", type=int, default=1, help="seed of the losses")
    ap.add_argument("--stats", help="write frame counts here (every second and on exit)")
    ap.add_argument("taps", nargs="+", help="TAP device names, one per host")
    a = ap.parse_args()
    rng = random.Random(a.seed)
    fds = [open_tap(t) for t in a.taps]
    stop = []
    signal.signal(signal.SIGTERM, lambda *_: stop.append(1))
    signal.signal(signal.SIGINT, lambda *_: stop.append(1))
    print("ready", flush=True)
    due = []  # (time, sequence, fd, frame): frames on their way
    seq = 0
    counts = {"in": 0, "sent": 0, "lost": 0, "multicast_dropped": 0, "undeliverable": 0}
    delay = a.delay / 1000.0
    next_stats = time.monotonic()

    def write_stats():
        if a.stats:
            with open(a.stats + ".tmp", "w") as f:
                f.write(" ".join(f"{k}={v}" for k, v in counts.items()) + "\n")
            os.replace(a.stats + ".tmp", a.stats)

    while not stop:
        if time.monotonic() >= next_stats:  # for the test's messages while the hub runs
            write_stats()
            next_stats = time.monotonic() + 1.0
        timeout = max(0.0, due[0][0] - time.monotonic()) if due else 0.5
        try:
            ready, _, _ = select.select(fds, [], [], timeout)
        except InterruptedError:
            continue
        now = time.monotonic()
        for fd in ready:
            while True:
                try:
                    frame = os.read(fd, 65536)
                except (BlockingIOError, OSError):
                    break
                counts["in"] += 1
                if a.no_multicast and frame[:3] == b"\x01\x00\x5e":
                    counts["multicast_dropped"] += 1
                    continue
                for out in fds:
                    if out == fd:
                        continue
                    if rng.random() * 100.0 < a.loss:
                        counts["lost"] += 1
                        continue
                    seq += 1
                    heapq.heappush(due, (now + delay, seq, out, frame))
        now = time.monotonic()
        while due and due[0][0] <= now:
            _, _, out, frame = heapq.heappop(due)
            try:
                os.write(out, frame)
                counts["sent"] += 1
            except OSError:  # the host's link is down (cut off) or its queue is full
                counts["undeliverable"] += 1
    write_stats()
    return 0


if __name__ == "__main__":
    sys.exit(main())
