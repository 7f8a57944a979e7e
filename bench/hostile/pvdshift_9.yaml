# pv double trailer lateral shift 9.0 in driving reverse (start and goal aligned to <0.1 deg), room 790.8 x 39.4 in; steer 11.8, jackknife 48.8; witness 0 cusp(s), length 16.86 m, min clearance 0.0605 m (margin 0.025), rot 0.0 deg, offset (0, 0), unit inch
name: pvdshift_9
units: {length: inch, angle: degree}
vehicle:
  wheelbase: 26.499999999999996
  length: 47.99999999999999
  width: 18.5
  rear_overhang: 9.0
  trailers:
    - {hitch_offset: 9.0, hitch_to_axle: 32.42121710032041, length: 41.08263006221216, width: 22.5}
    - {hitch_offset: 8.588554545589608, hitch_to_axle: 25.94854213260828, length: 32.742430720340565, width: 22.5}
start: {x: 662.8805862343677, y: -9.01947261029916, steer: 0.0, heading: [3.4787316828507215e-16, -1.0311293879537891e-07, -6.469309379882659e-07]}
goal:  {x: 0.0, y: 0.0, steer: 0.0, heading: [0.0, 0.0, 0.0]}
limits: {steer: 11.833897997621932, jackknife: [48.763623394338076, 48.763623394338076]}
room: {polygon: [[-86.57000383833964, -25.418691353535824], [704.2617928106548, -25.418691353535824], [704.2617928106548, 14.016124814575823], [-86.57000383833964, 14.016124814575823]]}
planner: {clearance_margin: 1.0}
