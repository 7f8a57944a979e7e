"""Python call overhead of cartrailer.plan on top of the plan itself:
Python's wall time of the call minus the C++ PlanScenario's (pipeline_ms),
over REPEATS calls. PYTHONPATH=build/python python3 python/call_overhead.py"""
import os
import statistics
import sys
import time

import cartrailer

path = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "scenarios",
                                                          "dock_trailer.yaml")
repeats = int(sys.argv[2]) if len(sys.argv) > 2 else 10
s = cartrailer.load_scenario(path)
overheads, plans = [], []
for _ in range(repeats):
    t0 = time.perf_counter()
    r = cartrailer.plan(s)
    wall = (time.perf_counter() - t0) * 1e3
    overheads.append(wall - r["pipeline_ms"])
    plans.append(r["pipeline_ms"])
print(f"{s.name}: plan {statistics.median(plans):.1f} ms (median of {repeats}); Python call overhead "
      f"median {statistics.median(overheads) * 1e3:.0f} us, max {max(overheads) * 1e3:.0f} us")
