# pv double trailer shifted 19.6 in sideways at the same x (-0.4 in off), ends aligned within 1.05 deg, room 359.9 x 51.3 in; steer 14.5, jackknife 53.0; witness 1 cusp(s), length 11.79 m, min clearance 0.0453 m (margin 0.025), rot 0.0 deg, offset (0, 0), unit inch
name: pvdshiftx_7
units: {length: inch, angle: degree}
vehicle:
  wheelbase: 26.499999999999996
  length: 47.99999999999999
  width: 18.5
  rear_overhang: 9.0
  trailers:
    - {hitch_offset: 9.0, hitch_to_axle: 35.270723056333765, length: 40.29496595119507, width: 22.5}
    - {hitch_offset: 4.384394167978524, hitch_to_axle: 31.067559229815114, length: 36.00918725910257, width: 22.5}
start: {x: 0.3650713708656663, y: 19.63965481223754, steer: 0.0, heading: [1.888454342118963e-15, 0.2361978937345108, 1.0452082531407845]}
goal:  {x: 0.0, y: 0.0, steer: 0.0, heading: [0.0, 0.0, 0.0]}
limits: {steer: 14.538336534499756, jackknife: [53.03026118443627, 53.03026118443627]}
room: {polygon: [[-318.194565953159, -14.4194557678483], [41.689052359050834, -14.4194557678483], [41.689052359050834, 36.87164063388397], [-318.194565953159, 36.87164063388397]]}
planner: {clearance_margin: 1.0}
