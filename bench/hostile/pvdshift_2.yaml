# pv double trailer lateral shift 17.4 in driving reverse (start and goal aligned to <0.1 deg), room 666.4 x 49.1 in; steer 12.4, jackknife 40.8; witness 0 cusp(s), length 13.60 m, min clearance 0.0571 m (margin 0.025), rot 0.0 deg, offset (0, 0), unit inch
name: pvdshift_2
units: {length: inch, angle: degree}
vehicle:
  wheelbase: 26.499999999999996
  length: 47.99999999999999
  width: 18.5
  rear_overhang: 9.0
  trailers:
    - {hitch_offset: 9.0, hitch_to_axle: 33.0, length: 39.0, width: 22.5}
    - {hitch_offset: 5.791822551772178, hitch_to_axle: 33.0, length: 39.0, width: 22.5}
start: {x: 533.3794438204278, y: 17.396307807210277, steer: 0.0, heading: [-6.460501696722769e-16, 3.302133316805231e-05, 0.0005213988342759725]}
goal:  {x: 0.0, y: 0.0, steer: 0.0, heading: [0.0, 0.0, 0.0]}
limits: {steer: 12.434519648984658, jackknife: [40.80965517388005, 40.80965517388005]}
room: {polygon: [[-89.75980794361539, -13.77908448982863], [576.6896167976895, -13.77908448982863], [576.6896167976895, 35.282230810186384], [-89.75980794361539, 35.282230810186384]]}
planner: {clearance_margin: 1.0}
