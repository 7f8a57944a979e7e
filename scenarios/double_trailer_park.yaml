# Experiment 3 of the paper (section V-C): the CATmobile with two trailers
# moves 5.3 in to the right, starting and ending aligned, inside a tight
# rectangle. Every number is that of ../shared/paper-experiments.md;
# planner settings below the line are ours.
name: double_trailer_park
units: {length: inch, angle: degree}

vehicle:
  wheelbase: 26.5
  length: 48
  width: 18.5
  rear_overhang: 9.0
  trailers:
    - hitch_offset: 9.0    # M0, on the car's rear bumper (chosen)
      hitch_to_axle: 33    # L1 (chosen)
      length: 39           # paper
      width: 22.5          # paper
    - hitch_offset: 6.0    # M1, at trailer 1's rear end (chosen)
      hitch_to_axle: 33    # L2 (chosen)
      length: 39
      width: 22.5

start: {x: 0, y: 0,    steer: 0, heading: [0, 0, 0]}   # chosen origin
goal:  {x: 0, y: -5.3, steer: 0, heading: [0, 0, 0]}   # paper: 5.3 to the right, aligned

limits:
  steer: 12                # paper
  jackknife: [60, 60]      # paper

room: {box: {x: [-130, 125], y: [-32, 18]}}   # chosen

# ---------------------------------------------------------------------------
planner:
  fourier_terms: 51        # chosen (the paper does not say)
  basis: fourier           # paper: a Fourier series
  steps: 250
  # Tracked in closed loop: a margin larger than the tracking error.
  clearance_margin: 1.0
  penalty_sharpness: 10
  max_goal_step: 0.5
  initial_guess: {shape: sinusoidal, speed_amplitude: 6, steer_amplitude: 0}   # paper: sinusoidal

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
