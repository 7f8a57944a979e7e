# pv double trailer shifted 16.0 in sideways at the same x (-1.4 in off), ends aligned within 0.78 deg, room 350.5 x 48.0 in; steer 15.5, jackknife 49.1; witness 1 cusp(s), length 11.23 m, min clearance 0.0499 m (margin 0.025), rot 0.0 deg, offset (0, 0), unit inch
name: pvdshiftx_5
units: {length: inch, angle: degree}
vehicle:
  wheelbase: 26.499999999999996
  length: 47.99999999999999
  width: 18.5
  rear_overhang: 9.0
  trailers:
    - {hitch_offset: 9.0, hitch_to_axle: 33.61499002593086, length: 42.162765895404675, width: 22.5}
    - {hitch_offset: 7.88124254389443, hitch_to_axle: 26.317528874873688, length: 34.83977118114631, width: 22.5}
start: {x: 1.4124580159858977, y: 16.00496836098059, steer: 0.0, heading: [5.466578358765419e-16, 0.18957546816309503, 0.7822758766737595]}
goal:  {x: 0.0, y: 0.0, steer: 0.0, heading: [0.0, 0.0, 0.0]}
limits: {steer: 15.54675501477913, jackknife: [49.05827962629178, 49.05827962629178]}
room: {polygon: [[-307.6023699102329, -14.712263795597748], [42.902791156931094, -14.712263795597748], [42.902791156931094, 33.26158819866354], [-307.6023699102329, 33.26158819866354]]}
planner: {clearance_margin: 1.0}
