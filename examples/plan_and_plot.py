"""Plans a scenario with the Python module and draws the path's footprints.
PYTHONPATH=build/python python3 examples/plan_and_plot.py scenarios/dock_trailer.yaml [out.png]
Without matplotlib it prints the plan's figures and skips the plot."""
import sys

import cartrailer

scenario = cartrailer.load_scenario(sys.argv[1] if len(sys.argv) > 1 else "scenarios/dock_trailer.yaml")
r = cartrailer.plan(scenario)
unit = scenario.length_unit
print(f"{scenario.name}: {r['status']} after {r['iterations']} iterations in {r['wall_time_ms']:.0f} ms; "
      f"min clearance {r['min_clearance'] / unit:.2f} {scenario.length_name}")
try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    print("matplotlib is not installed: no plot")
    sys.exit(0 if r["converged"] else 1)

nodes = r["nodes"]
fig, ax = plt.subplots(figsize=(8, 6))
for k in range(0, nodes.shape[1], max(1, nodes.shape[1] // 20)):
    for body in scenario.vehicle.footprints(nodes[:, k]):
        closed = list(body) + [body[0]]
        ax.plot([p[0] / unit for p in closed], [p[1] / unit for p in closed], lw=0.5, color="tab:blue")
ax.plot(nodes[0] / unit, nodes[1] / unit, color="tab:red", label="rear axle")
ax.set_aspect("equal")
ax.set_xlabel(scenario.length_name)
ax.legend()
out = sys.argv[2] if len(sys.argv) > 2 else "plan.png"
fig.savefig(out, dpi=120)
print(f"plot in {out}")
sys.exit(0 if r["converged"] else 1)
