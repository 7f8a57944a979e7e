# Session 25: bench/paper_variants.py var 60 1, var_double_50 (not feasible by construction; converges): the paper's double trailer shifted 8 in sideways and 3 in back in a corridor 50 in wide; no search finds a path, the named guesses stall, the lane change converges.
name: double_trailer_lane_change
units: {length: inch, angle: degree}
vehicle:
  wheelbase: 25.556691828415914
  length: 46.29136633071562
  width: 17.841464106629978
  rear_overhang: 8.679631187009178
  trailers: 
    - {hitch_offset: 8.679631187009178, hitch_to_axle: 36.721, length: 39, width: 22.5}
    - {hitch_offset: 6.0, hitch_to_axle: 36.721, length: 39, width: 22.5}

start: {x: 0, y: 0, steer: 0, heading: [0, 0, 0]}
goal:  {x: -3.047, y: -8.104, steer: 0, heading: [0, 0, 0]}
limits: {steer: 13.47, jackknife: [65.7, 65.7]}
room: {box: {x: [-130, 125], y: [-32.000, 18]}}
planner: {clearance_margin: 1.0}
