# Experiment 1 with the steering limit relaxed to 35 degrees (section V-A): the CATmobile, no trailer, parallel
# parks between two boxes 63 in apart. Every number is that of
# ../shared/paper-experiments.md (paper or chosen there); planner settings
# below the line are this project's.
name: parallel_park_35deg
units: {length: inch, angle: degree}

vehicle:
  wheelbase: 26.5        # L0, paper
  length: 48             # paper
  width: 18.5            # paper
  rear_overhang: 9.0     # rear axle to rear bumper, chosen (front overhang 12.5)
  trailers: []

start: {x: -10, y: -15, steer: 0, heading: [0]}   # paper
goal:  {x: -10, y: -48, steer: 0, heading: [0]}   # paper

limits:
  steer: 35              # the paper's relaxed limit (15 iterations there, against 135)

room: {box: {x: [-150, 150], y: [-100, 40]}}      # chosen: floor below the boxes is free

obstacles:
  - name: rear_box       # chosen; 7.5 in behind the parked car
    box: {x: [-50.5, -26.5], y: [-57.25, -38.75]}
  - name: front_box      # chosen; 7.5 in ahead of the parked car
    box: {x: [36.5, 60.5], y: [-57.25, -38.75]}

# ---------------------------------------------------------------------------
planner:
  fourier_terms: 51      # paper
  basis: fourier         # paper: a Fourier series
  steps: 400
  # This plan is the one tracked in closed loop (cartrailer simulate): its
  # margin is larger than the tracking error on the realistic CATmobile.
  clearance_margin: 1.0
  penalty_sharpness: 4
  max_goal_step: off     # full Newton steps toward the goal
  initial_guess: {shape: forward_backward_forward, speed_amplitude: 6}   # paper's guess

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
