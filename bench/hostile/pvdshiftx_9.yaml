# pv double trailer shifted 7.1 in sideways at the same x (-0.4 in off), ends aligned within 0.40 deg, room 336.9 x 40.1 in; steer 16.4, jackknife 52.0; witness 1 cusp(s), length 10.53 m, min clearance 0.0451 m (margin 0.025), rot 0.0 deg, offset (0, 0), unit inch
name: pvdshiftx_9
units: {length: inch, angle: degree}
vehicle:
  wheelbase: 26.499999999999996
  length: 47.99999999999999
  width: 18.5
  rear_overhang: 9.0
  trailers:
    - {hitch_offset: 9.0, hitch_to_axle: 33.0, length: 39.0, width: 22.5}
    - {hitch_offset: 5.120506712918952, hitch_to_axle: 33.0, length: 39.0, width: 22.5}
start: {x: 0.0, y: 0.0, steer: 0.0, heading: [0.0, 0.0, 0.0]}
goal:  {x: -0.3604004931042493, y: 7.113307851067725, steer: 0.0, heading: [9.93923337957349e-17, 0.06913986430782415, 0.4015996563880125]}
limits: {steer: 16.418522723999104, jackknife: [51.968470636751434, 51.968470636751434]}
room: {polygon: [[-295.0386516449189, -14.176390933229413], [41.90648682151589, -14.176390933229413], [41.90648682151589, 25.922463578179116], [-295.0386516449189, 25.922463578179116]]}
planner: {clearance_margin: 1.0}
