# pv double trailer reversing straight (entry offset 0.9 in) into a dead-end corridor 26.4 in wide (widest body 22.5), 249 in long; steer 17.2, jackknife 44.3; witness 0 cusp(s), length 8.34 m, min clearance 0.0501 m (margin 0.025), rot 0.0 deg, offset (0, 0), unit inch
name: pvdcorr_0
units: {length: inch, angle: degree}
vehicle:
  wheelbase: 26.499999999999996
  length: 47.99999999999999
  width: 18.5
  rear_overhang: 9.0
  trailers:
    - {hitch_offset: 9.0, hitch_to_axle: 33.0, length: 39.0, width: 22.5}
    - {hitch_offset: 5.354155087191368, hitch_to_axle: 33.0, length: 39.0, width: 22.5}
start: {x: 328.48965514328177, y: 0.861821112072614, steer: 0.0, heading: [2.981770013872047e-16, 0.2845239839973715, 0.506916200160016]}
goal:  {x: 0.0, y: 0.0, steer: 0.0, heading: [0.0, 0.0, 0.0]}
limits: {steer: 17.16409321280755, jackknife: [44.33211783492728, 44.33211783492728]}
room: {polygon: [[-89.06703197461144, -30.734210965419834], [375.47393758089726, -30.734210965419834], [375.47393758089726, 31.451598157353494], [-89.06703197461144, 31.451598157353494]]}
obstacles:
  - {name: wall_r, polygon: [[-89.06703197461144, -30.734210965419834], [162.28064015634158, -30.734210965419834], [162.28064015634158, -13.223559451582814], [-89.06703197461144, -13.223559451582814]]}
  - {name: wall_l, polygon: [[-89.06703197461144, 13.223559451582814], [162.28064015634158, 13.223559451582814], [162.28064015634158, 31.451598157353494], [-89.06703197461144, 31.451598157353494]]}
planner: {clearance_margin: 1.0}
