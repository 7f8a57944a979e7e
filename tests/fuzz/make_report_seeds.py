#!/usr/bin/env python3
"""Writes seeds for the report harness (report_fuzz.cpp) from real run
directories of `cartrailer simulate` (docs/fuzzing.md):

    tests/fuzz/make_report_seeds.py OUT_DIR RUN_DIR...

A seed is one byte choosing the scenario (0 parallel_park, 1 dock_trailer,
2 double_trailer_park: the run's scenario.yaml must be that file of
scenarios/), then plan.json, path.csv, trajectory.csv, log.csv, summary.json
and calibration.csv separated by NUL bytes. To keep each seed at a few KB the
CSV files keep a handful of evenly spaced rows (first and last included) and
plan.json's per-iteration arrays their first three values. Per run it writes
the full set and the plan-only set (plan.json and path.csv)."""
import json
import os
import sys

SCENARIOS = ["parallel_park", "dock_trailer", "double_trailer_park"]


def decimate_csv(text, rows):
    lines = [l for l in text.splitlines() if l]
    header, data = lines[0], lines[1:]
    if len(data) > rows:
        step = (len(data) - 1) / (rows - 1)
        data = [data[round(i * step)] for i in range(rows)]
    return "\n".join([header] + data) + "\n"


def shorten(value):
    if isinstance(value, list):
        return [shorten(v) for v in value[:3]]
    if isinstance(value, dict):
        return {k: shorten(v) for k, v in value.items()}
    return value


def main():
    out_dir, runs = sys.argv[1], sys.argv[2:]
    os.makedirs(out_dir, exist_ok=True)
    for run in runs:
        def read(name):
            with open(os.path.join(run, name)) as f:
                return f.read()
        scenario = json.loads(read("plan.json"))["scenario"]
        selector = bytes([SCENARIOS.index(scenario)])
        plan = json.dumps(shorten(json.loads(read("plan.json"))), separators=(",", ":"))
        path = decimate_csv(read("path.csv"), 12)
        parts = [plan, path]
        full = parts + [decimate_csv(read("trajectory.csv"), 8), decimate_csv(read("log.csv"), 4),
                        json.dumps(json.loads(read("summary.json")), separators=(",", ":"))]
        if os.path.exists(os.path.join(run, "calibration.csv")):
            full.append(decimate_csv(read("calibration.csv"), 8))
        for tag, files in (("plan", parts), ("simulate", full)):
            with open(os.path.join(out_dir, f"{scenario}_{tag}"), "wb") as f:
                f.write(selector + b"\0".join(p.encode() for p in files))


if __name__ == "__main__":
    main()
