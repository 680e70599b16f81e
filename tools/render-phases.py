#!/usr/bin/env python3
"""Where `strata render` spends its time: runs it RUNS times with --verbose under /usr/bin/time and prints
the median of each phase and of the wall time (docs/benchmarks.md, "Where strata render spends its time").
Several binaries, comma-separated, are run interleaved (a, b, b, a, ...), so that a machine busy with
other work weighs on each alike.

  tools/render-phases.py RUNS BINARY[,BINARY...] [render arguments]
  tools/render-phases.py 7 build/release/app/strata
"""
import collections
import re
import statistics
import subprocess
import sys

runs, binaries = int(sys.argv[1]), sys.argv[2].split(",")
args = sys.argv[3:] or ["resources/projects/cascades.strata.json", "-o", "/tmp/strata-phases.png"]
phases = {b: collections.OrderedDict() for b in binaries}
walls = {b: [] for b in binaries}
for i in range(runs):
    for b in binaries if i % 2 == 0 else binaries[::-1]:
        r = subprocess.run(["/usr/bin/time", "-f", "TIME %e", b, "render", *args, "--verbose"],
                           capture_output=True, text=True)
        for line in r.stderr.splitlines():
            m = re.match(r"^(\s+)(.*?)\s+([\d.]+) ms(?:\s+\(at\s+([\d.]+) ms\))?", line)
            if m:
                phases[b].setdefault((len(m.group(1)) - 2, m.group(2)), []).append(
                    (float(m.group(3)), float(m.group(4) or 0)))
            elif line.startswith("TIME"):
                walls[b].append(float(line.split()[1]))
for b in binaries:
    print(f"{b} ({runs} runs, medians; 'at': when the phase started)")
    for (indent, name), values in phases[b].items():
        ms = statistics.median(v[0] for v in values)
        at = statistics.median(v[1] for v in values)
        print(f"  {' ' * indent}{name:{38 - indent}s} {ms:7.0f} ms  at {at:6.0f} ms")
    print(f"  {'/usr/bin/time wall':38s} {statistics.median(walls[b]):7.2f} s  (runs: {sorted(walls[b])})")
