"""Speed of the Python module against the Rust solve and the CLI (BENCHMARKS.md, issue 31).

Run from the repository's top folder, on a quiet machine, after `pip install ./python` and
`cargo build --release --no-default-features --features cli`:

    python python/benches/bench_model.py [--cli target/release/tracksteer]

It prints three figures:
- the overhead of `m.steady(left=6.0, right=4.0)` over the bare Rust solve of the same
  drive (`Model._time_solve`), median of 3000 calls, three rounds;
- a 10 000-point `steady_sweep` (left 1..8 m/s, right 4 m/s), median of 5;
- `m.limit(radius="64 ft", samples=400)` on scenes/report_doubts.toml against
  `tracksteer limit scenes/report_doubts.toml --radius 64ft --samples 400 --json` (process
  start and JSON printing included), median of 5 each.
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import time
from typing import Callable

import numpy as np

import tracksteer as ts


def median_time(f: Callable[[], object], n: int) -> float:
    """Median seconds of `n` calls of `f`."""
    times = []
    for _ in range(n):
        t = time.perf_counter()
        f()
        times.append(time.perf_counter() - t)
    return statistics.median(times)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--cli", default="target/release/tracksteer")
    args = ap.parse_args()
    print(f"cores: {os.cpu_count()}, tracksteer {ts.__version__}")

    m = ts.Model.from_scene("scenes/m113_redwood_7b.toml")
    for round_ in range(3):
        bare = m._time_solve(6.0, 4.0, 3000)
        call = median_time(lambda: m.steady(left=6.0, right=4.0), 3000)
        print(
            f"steady, round {round_ + 1}: Rust solve {bare * 1e6:.2f} us, "
            f"m.steady {call * 1e6:.2f} us, overhead {(call - bare) * 1e6:.2f} us"
        )

    left = np.linspace(1.0, 8.0, 10_000)
    sweep = median_time(lambda: m.steady_sweep(left=left, right=4.0), 5)
    converged = int(m.steady_sweep(left=left, right=4.0)["converged"].sum())
    print(f"steady_sweep of 10 000 points: {sweep:.3f} s ({converged} converged)")

    d = ts.Model.from_scene("scenes/report_doubts.toml")
    py = median_time(lambda: d.limit(radius="64 ft", samples=400), 5)
    cmd = [args.cli, "limit", "scenes/report_doubts.toml", "--radius", "64ft", "--samples", "400", "--json"]
    cli = median_time(lambda: subprocess.run(cmd, capture_output=True, check=True), 5)
    print(f"limit 64 ft, 400 samples: Python {py:.3f} s, CLI {cli:.3f} s, ratio {py / cli:.3f}")


if __name__ == "__main__":
    main()
