# pv double trailer lateral shift 17.5 in driving forward (start and goal aligned to <0.1 deg), room 766.0 x 50.0 in; steer 12.8, jackknife 48.3; witness 0 cusp(s), length 16.16 m, min clearance 0.0450 m (margin 0.025), rot 0.0 deg, offset (0, 0), unit inch
name: pvdshift_4
units: {length: inch, angle: degree}
vehicle:
  wheelbase: 26.499999999999996
  length: 47.99999999999999
  width: 18.5
  rear_overhang: 9.0
  trailers:
    - {hitch_offset: 9.0, hitch_to_axle: 33.0, length: 39.0, width: 22.5}
    - {hitch_offset: 5.8390772055531315, hitch_to_axle: 33.0, length: 39.0, width: 22.5}
start: {x: 0.0, y: 0.0, steer: 0.0, heading: [0.0, 0.0, 0.0]}
goal:  {x: 634.1516818617886, y: 17.481856565887785, steer: 0.0, heading: [1.7890620083232284e-15, 1.8430162975790085e-06, 3.532887718633163e-05]}
limits: {steer: 12.79942512510166, jackknife: [48.27956037489262, 48.27956037489262]}
room: {polygon: [[-88.612429558709, -15.88496543436092], [677.3713777227347, -15.88496543436092], [677.3713777227347, 34.14303421922785], [-88.612429558709, 34.14303421922785]]}
planner: {clearance_margin: 1.0}
