#!/usr/bin/env python3
"""A test aid (tests/generator/imc/data/README.md): connects to an IMC TCP server (DUNE's back seat server, port 6006), sends
the bytes of the given files (IMC packets written by imc_tool) after --delay seconds, and records everything the
server sends for --seconds seconds into OUT. It parses nothing: imc_tool (the project's own decoder) reads OUT.

    tcp_exchange.py HOST PORT OUT [--send FILE ...] [--delay S] [--seconds S]
"""
import argparse
import socket
import time


def main():
    p = argparse.ArgumentParser()
    p.add_argument("host")
    p.add_argument("port", type=int)
    p.add_argument("out")
    p.add_argument("--send", nargs="*", default=[])
    p.add_argument("--delay", type=float, default=1.0)
    p.add_argument("--seconds", type=float, default=10.0)
    a = p.parse_args()
    s = socket.create_connection((a.host, a.port), timeout=5)
    s.settimeout(0.2)
    received = bytearray()
    start = time.monotonic()
    pending = list(a.send)
    while time.monotonic() - start < a.seconds:
        if pending and time.monotonic() - start >= a.delay:
            with open(pending.pop(0), "rb") as f:
                s.sendall(f.read())
        try:
            chunk = s.recv(65536)
            if not chunk:
                break
            received += chunk
        except socket.timeout:
            pass
    s.close()
    with open(a.out, "wb") as f:
        f.write(received)
    print(f"{len(received)} bytes in {time.monotonic() - start:.1f} s")


if __name__ == "__main__":
    main()
