# pv double trailer lateral shift 16.7 in driving reverse (start and goal aligned to <0.1 deg), room 764.1 x 46.6 in; steer 11.5, jackknife 62.9; witness 0 cusp(s), length 16.12 m, min clearance 0.0549 m (margin 0.025), rot 0.0 deg, offset (0, 0), unit inch
name: pvdshift_5
units: {length: inch, angle: degree}
vehicle:
  wheelbase: 26.499999999999996
  length: 47.99999999999999
  width: 18.5
  rear_overhang: 9.0
  trailers:
    - {hitch_offset: 9.0, hitch_to_axle: 33.0, length: 39.0, width: 22.5}
    - {hitch_offset: 5.44588863424048, hitch_to_axle: 33.0, length: 39.0, width: 22.5}
start: {x: 632.7070062781327, y: 16.73929231753924, steer: 0.0, heading: [3.1805546814635168e-15, 1.4974661058194258e-06, 2.8767122282240033e-05]}
goal:  {x: 0.0, y: 0.0, steer: 0.0, heading: [0.0, 0.0, 0.0]}
limits: {steer: 11.537779532545155, jackknife: [62.92986146801597, 62.92986146801597]}
room: {polygon: [[-90.07425393279271, -13.838886072474496], [674.0348174998742, -13.838886072474496], [674.0348174998742, 32.7600066808218], [-90.07425393279271, 32.7600066808218]]}
planner: {clearance_margin: 1.0}
