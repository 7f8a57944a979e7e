# pv double trailer lateral shift 24.5 in driving forward (start and goal aligned to <0.1 deg), room 686.5 x 54.9 in; steer 14.8, jackknife 44.3; witness 0 cusp(s), length 14.22 m, min clearance 0.0532 m (margin 0.025), rot 0.0 deg, offset (0, 0), unit inch
name: pvdshift_0
units: {length: inch, angle: degree}
vehicle:
  wheelbase: 26.499999999999996
  length: 47.99999999999999
  width: 18.5
  rear_overhang: 9.0
  trailers:
    - {hitch_offset: 9.0, hitch_to_axle: 33.0, length: 39.0, width: 22.5}
    - {hitch_offset: 5.354155087191368, hitch_to_axle: 33.0, length: 39.0, width: 22.5}
start: {x: 0.0, y: 0.0, steer: 0.0, heading: [0.0, 0.0, 0.0]}
goal:  {x: 556.7221226977076, y: -24.545964437619713, steer: 0.0, heading: [3.4787316828507215e-16, -3.655249447843844e-05, -0.0005759771931393514]}
limits: {steer: 14.776062141871702, jackknife: [44.33211783492728, 44.33211783492728]}
room: {polygon: [[-88.44705136023696, -40.51103306766686], [598.0657570839761, -40.51103306766686], [598.0657570839761, 14.354991342367752], [-88.44705136023696, 14.354991342367752]]}
planner: {clearance_margin: 1.0}
