# pv double trailer lateral shift 19.6 in driving forward (start and goal aligned to <0.1 deg), room 730.9 x 49.4 in; steer 12.0, jackknife 43.6; witness 0 cusp(s), length 15.41 m, min clearance 0.0670 m (margin 0.025), rot 0.0 deg, offset (0, 0), unit inch
name: pvdshift_6
units: {length: inch, angle: degree}
vehicle:
  wheelbase: 26.499999999999996
  length: 47.99999999999999
  width: 18.5
  rear_overhang: 9.0
  trailers:
    - {hitch_offset: 9.0, hitch_to_axle: 32.32613778802315, length: 38.592086988508484, width: 22.5}
    - {hitch_offset: 5.683735236664682, hitch_to_axle: 23.783158802422857, length: 33.87681288757205, width: 22.5}
start: {x: 0.0, y: 0.0, steer: 0.0, heading: [0.0, 0.0, 0.0]}
goal:  {x: 604.6031452659777, y: 19.571272626940463, steer: 0.0, heading: [6.708982531212105e-16, 7.2448459510446395e-06, 3.208126103055527e-05]}
limits: {steer: 11.954001779518983, jackknife: [43.55732793903722, 43.55732793903722]}
room: {polygon: [[-84.63026622851457, -14.199807371762436], [646.2392251945394, -14.199807371762436], [646.2392251945394, 35.16270336455631], [-84.63026622851457, 35.16270336455631]]}
planner: {clearance_margin: 1.0}
