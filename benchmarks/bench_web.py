"""The playground's plan round trip over HTTP (issue 16: at most 50 ms for the hybrid on map 1).

    make bench            (or: .venv/bin/python benchmarks/bench_web.py)

Starts ``hapf serve`` on a free port, as a user would, and times POST /api/plan from
request to parsed response on one kept-alive connection: the hybrid on the paper's
map 1 by name, and the same with the page's edited occupancy in the body (what a drag
sends once the map was drawn on: 240 000 cells, base64). Medians and 95th percentiles
of 60 requests after 5 to warm up. Writes benchmarks/results/web.md and web.json.
"""

from __future__ import annotations

import base64
import http.client
import json
import socket
import statistics
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_peers import write_results

import hapf


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _round_trips(conn: http.client.HTTPConnection, body: dict[str, Any], n: int) -> list[float]:
    payload = json.dumps(body).encode()
    times = []
    for _ in range(n):
        t0 = time.perf_counter()
        conn.request("POST", "/api/plan", payload, {"Content-Type": "application/json"})
        reply = json.loads(conn.getresponse().read())
        times.append(time.perf_counter() - t0)
        if reply.get("status") != "REACHED":
            raise AssertionError(f"the plan did not reach the goal: {reply}")
    return times


def main() -> int:
    port = _free_port()
    server = subprocess.Popen([sys.executable, "-m", "hapf", "serve", "--port", str(port)],
                              stderr=subprocess.DEVNULL)
    try:
        for _ in range(300):
            try:
                conn = http.client.HTTPConnection("127.0.0.1", port, timeout=30)
                conn.request("GET", "/api/maps")
                conn.getresponse().read()
                break
            except OSError:
                time.sleep(0.1)
        else:
            raise RuntimeError("hapf serve did not start")
        occ = np.asarray(hapf.paper_map(1).occupancy, dtype=np.uint8)
        cases = {
            "hybrid, map1 by name": {"map": "map1", "method": "hybrid"},
            "hybrid, map1 with its edited occupancy": {
                "map": "map1", "method": "hybrid",
                "occupancy": base64.b64encode(occ.tobytes()).decode()},
        }
        rows = []
        for name, body in cases.items():
            _round_trips(conn, body, 5)
            t = sorted(_round_trips(conn, body, 60))
            rows.append({"case": name, "median_ms": 1e3 * statistics.median(t),
                         "p95_ms": 1e3 * t[int(0.95 * (len(t) - 1))], "requests": len(t)})
    finally:
        server.terminate()
        server.wait(10)
    lines = ["# Playground: plan round trips over HTTP", "",
             "POST /api/plan to `hapf serve` on 127.0.0.1, one kept-alive connection "
             "(benchmarks/bench_web.py). Target: 50 ms.", "",
             "| request | median ms | p95 ms |", "|---|---|---|"]
    lines += [f"| {r['case']} | {r['median_ms']:.1f} | {r['p95_ms']:.1f} |" for r in rows]
    text = "\n".join(lines) + "\n"
    write_results("web", text, rows)
    return 0


if __name__ == "__main__":
    sys.exit(main())
