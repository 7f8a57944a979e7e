# pv double trailer shifted 10.6 in sideways at the same x (1.9 in off), ends aligned within 0.76 deg, room 337.2 x 42.6 in; steer 15.3, jackknife 46.1; witness 1 cusp(s), length 10.43 m, min clearance 0.0575 m (margin 0.025), rot 0.0 deg, offset (0, 0), unit inch
name: pvdshiftx_8
units: {length: inch, angle: degree}
vehicle:
  wheelbase: 26.499999999999996
  length: 47.99999999999999
  width: 18.5
  rear_overhang: 9.0
  trailers:
    - {hitch_offset: 9.0, hitch_to_axle: 33.0, length: 39.0, width: 22.5}
    - {hitch_offset: 5.784486451686265, hitch_to_axle: 33.0, length: 39.0, width: 22.5}
start: {x: 0.0, y: 0.0, steer: 0.0, heading: [0.0, 0.0, 0.0]}
goal:  {x: 1.8675403019682453, y: -10.598190378667768, steer: 0.0, heading: [3.4787316828507215e-16, -0.1366964874643101, -0.7550649282344136]}
limits: {steer: 15.301682905010223, jackknife: [46.066252796489984, 46.066252796489984]}
room: {polygon: [[-292.9880115701472, -28.430753335160034], [44.21610689327144, -28.430753335160034], [44.21610689327144, 14.164912888918458], [-292.9880115701472, 14.164912888918458]]}
planner: {clearance_margin: 1.0}
