#!/usr/bin/env python3
"""Random variants of the paper's three experiments, for `cartrailer benchmark`.

    bench/paper_variants.py OUT_DIR COUNT SEED
    cartrailer benchmark OUT_DIR --json

Each variant takes one of the paper's scenes (a parallel park between two
boxes, a trailer backed into a dock, a double trailer shifted sideways in a
corridor; every third one of each) and varies it as a user would: the car
scaled by 0.9-1.1, trailers 0.85-1.15 as long (and, at the dock, as wide),
the slot 3.5-12 in longer than the car at each end (the paper's: 7.5), the
dock moved by up to 25 in and 2.5-7 in wider than the trailer at each side,
the double trailer's goal 2-12 in to the side and up to 30 in ahead or
behind, other start poses, steering limits of 10-35 degrees and jackknife
limits of 45-80, and no planner settings but the margin (1 in).

Unlike `cartrailer generate`, the variants are not feasible by
construction: a variant that does not converge may have no solution (the
tightest slots at small steering limits). The success rates are lower
bounds. docs/planner.md ("Session 18") has the figures of COUNT 60, SEED 1.
"""
import random, sys, os
if len(sys.argv) != 4 or not sys.argv[2].isdigit() or not sys.argv[3].lstrip("-").isdigit():
  sys.exit("usage: paper_variants.py OUT_DIR COUNT SEED (COUNT >= 0 and SEED integers)")
out = sys.argv[1]; n = int(sys.argv[2]); seed = int(sys.argv[3])
os.makedirs(out, exist_ok=True)
CAR = """vehicle:
  wheelbase: {wb}
  length: {L}
  width: {W}
  rear_overhang: {ro}
  trailers: {tr}
"""
def tr(h, l, length, w): return f"\n    - {{hitch_offset: {h}, hitch_to_axle: {l}, length: {length}, width: {w}}}"
for i in range(n):
  r = random.Random(seed * 1000 + i)
  fam = ['pp', 'dock', 'double'][i % 3]
  s = r.uniform(0.9, 1.1)  # car scale
  wb, L, W, ro = 26.5 * s, 48 * s, 18.5 * s, 9.0 * s
  if fam == 'pp':
    play = r.uniform(3.5, 12)   # per end
    gap = L + 2 * play
    gx = -10 + r.uniform(-20, 20)
    rear_end = gx - ro - play
    front_start = rear_end + gap
    gy = -48 + r.uniform(-2, 2)
    depth = r.uniform(-1, 3)
    y0, y1 = -57.25 - depth, -38.75 + r.uniform(-2, 2)
    sx, sy, sh = r.uniform(-40, 30), r.uniform(-22, -10), r.uniform(-10, 10)
    steer = r.choice([r.uniform(10, 15), r.uniform(15, 35)])
    y = f"""name: var_pp_{i}
units: {{length: inch, angle: degree}}
{CAR.format(wb=wb, L=L, W=W, ro=ro, tr='[]')}
start: {{x: {sx:.3f}, y: {sy:.3f}, steer: 0, heading: [{sh:.2f}]}}
goal:  {{x: {gx:.3f}, y: {gy:.3f}, steer: 0, heading: [0]}}
limits: {{steer: {steer:.2f}}}
room: {{box: {{x: [-150, 150], y: [-100, 40]}}}}
obstacles:
  - {{name: rear_box, box: {{x: [{rear_end-24:.3f}, {rear_end:.3f}], y: [{y0:.3f}, {y1:.3f}]}}}}
  - {{name: front_box, box: {{x: [{front_start:.3f}, {front_start+24:.3f}], y: [{y0:.3f}, {y1:.3f}]}}}}
planner: {{clearance_margin: 1.0}}
"""
  elif fam == 'dock':
    tw = 22.5 * r.uniform(0.85, 1.15)
    gap = tw + 2 * r.uniform(2.5, 7)
    dx = r.uniform(-25, 25)
    tl = 33 * r.uniform(0.85, 1.15)
    # the trailer's rear end (axle - its overhang 6) 0.5-4 in above the margin over the floor at -64
    gy = -64 + 1.0 + r.uniform(0.5, 4) + 6 + tl + 9.0 * s
    sx, sy, sh = r.uniform(-100, -50) + dx, r.uniform(-25, 5), r.uniform(-15, 15)
    steer, jk = r.uniform(10, 20), r.uniform(50, 80)
    y = f"""name: var_dock_{i}
units: {{length: inch, angle: degree}}
{CAR.format(wb=wb, L=L, W=W, ro=ro, tr=tr(9.0*s, round(tl,3), round(tl+6,3), round(tw,3)))}
start: {{x: {sx:.3f}, y: {sy:.3f}, steer: 0, heading: [{sh:.2f}, {sh:.2f}]}}
goal:  {{x: {dx:.3f}, y: {gy:.3f}, steer: 0, heading: [90, 90]}}
limits: {{steer: {steer:.2f}, jackknife: [{jk:.1f}]}}
room: {{box: {{x: [-160, 120], y: [-64, 110]}}}}
obstacles:
  - {{name: left_dock, box: {{x: [{dx-gap/2-24:.3f}, {dx-gap/2:.3f}], y: [-64, -40]}}}}
  - {{name: right_dock, box: {{x: [{dx+gap/2:.3f}, {dx+gap/2+24:.3f}], y: [-64, -40]}}}}
planner: {{clearance_margin: 1.0}}
"""
  else:
    gy = -r.uniform(2, 12); gx = r.uniform(-30, 30)
    steer, jk = r.uniform(10, 20), r.uniform(45, 70)
    tl = 33 * r.uniform(0.85, 1.15)
    ylo = min(-32, gy - 22.5 / 2 - r.uniform(8, 16))
    y = f"""name: var_double_{i}
units: {{length: inch, angle: degree}}
{CAR.format(wb=wb, L=L, W=W, ro=ro, tr=tr(9.0*s, round(tl,3), 39, 22.5) + tr(6.0, round(tl,3), 39, 22.5))}
start: {{x: 0, y: 0, steer: 0, heading: [0, 0, 0]}}
goal:  {{x: {gx:.3f}, y: {gy:.3f}, steer: 0, heading: [0, 0, 0]}}
limits: {{steer: {steer:.2f}, jackknife: [{jk:.1f}, {jk:.1f}]}}
room: {{box: {{x: [-130, 125], y: [{ylo:.3f}, 18]}}}}
planner: {{clearance_margin: 1.0}}
"""
  open(f"{out}/{y.split(chr(10))[0].split(': ')[1]}.yaml", "w").write(y)
