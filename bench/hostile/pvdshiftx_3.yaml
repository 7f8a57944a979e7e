# pv double trailer shifted 6.1 in sideways at the same x (-1.1 in off), ends aligned within 0.38 deg, room 335.1 x 38.4 in; steer 16.0, jackknife 55.4; witness 1 cusp(s), length 10.31 m, min clearance 0.0683 m (margin 0.025), rot 0.0 deg, offset (0, 0), unit inch
name: pvdshiftx_3
units: {length: inch, angle: degree}
vehicle:
  wheelbase: 26.499999999999996
  length: 47.99999999999999
  width: 18.5
  rear_overhang: 9.0
  trailers:
    - {hitch_offset: 9.0, hitch_to_axle: 33.0, length: 39.0, width: 22.5}
    - {hitch_offset: 5.010139692944891, hitch_to_axle: 33.0, length: 39.0, width: 22.5}
start: {x: 0.0, y: 0.0, steer: 0.0, heading: [0.0, 0.0, 0.0]}
goal:  {x: -1.1438724410769798, y: 6.144651277007746, steer: 0.0, heading: [8.448348372637467e-16, 0.06786904044922787, 0.38337734499708204]}
limits: {steer: 15.962171501971138, jackknife: [55.37756379887714, 55.37756379887714]}
room: {polygon: [[-292.7182269991544, -14.48876923108733], [42.35665902351933, -14.48876923108733], [42.35665902351933, 23.958244477871155], [-292.7182269991544, 23.958244477871155]]}
planner: {clearance_margin: 1.0}
