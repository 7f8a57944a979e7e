# Experiment 2 of the paper (section V-B): the CATmobile with one trailer
# hitched on its rear bumper backs the trailer into a loading dock 30.5 in
# wide (4 in of clearance each side). Every number is that of
# ../shared/paper-experiments.md; planner settings below the line are ours.
name: dock_trailer
units: {length: inch, angle: degree}

vehicle:
  wheelbase: 26.5
  length: 48
  width: 18.5
  rear_overhang: 9.0
  trailers:
    - hitch_offset: 9.0    # M0: hitch on the car's rear bumper, 9 behind its axle (chosen)
      hitch_to_axle: 33    # L1 (chosen)
      length: 39           # tongue tip to rear end (paper); rear overhang 6
      width: 22.5          # paper

start: {x: -69, y: -12.875, steer: 0, heading: [0, 0]}    # paper
goal:  {x: 0,   y: -12.875, steer: 0, heading: [90, 90]}  # paper

limits:
  steer: 12                # paper
  jackknife: [70]          # paper

room: {box: {x: [-122, 90], y: [-64, 110]}}  # chosen

obstacles:
  - name: left_dock        # chosen
    box: {x: [-39.25, -15.25], y: [-64, -40]}
  - name: right_dock       # chosen
    box: {x: [15.25, 39.25], y: [-64, -40]}

# ---------------------------------------------------------------------------
planner:
  fourier_terms: 51        # paper
  basis: fourier           # paper: a Fourier series
  steps: 400
  # Tracked in closed loop: a margin larger than the tracking error.
  clearance_margin: 1.0
  penalty_sharpness: 10
  max_goal_step: off       # full Newton steps toward the goal
  initial_guess: {shape: sinusoidal, speed_amplitude: 6, steer_amplitude: 0.5}  # paper: sinusoidal
  stages:                  # paper: first without the dock, then with it
    - {name: without_dock, obstacles: []}
    - {name: with_dock, obstacles: all}

# ---------------------------------------------------------------------------
# Trajectory generation and tracking (paper-experiments.md, last table).
trajectory:
  max_speed: 6               # in/s
  min_speed: 0.5             # in/s, end speed
  ramp_fraction: 0.1         # of the duration, at each end
  set_point_interval: 0.05   # s
  max_steer_rate: 30         # deg/s
tracking:                    # LQR weights by Bryson's rule: Q = 1/tol^2, R = 1/tol^2, P_N = factor Q
  position_tolerance: 1.0    # in
  angle_tolerance: 5         # deg (steer and headings)
  speed_tolerance: 2         # in/s
  steer_rate_tolerance: 20   # deg/s
  terminal_factor: 10
