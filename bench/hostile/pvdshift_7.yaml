# pv double trailer lateral shift 10.6 in driving forward (start and goal aligned to <0.1 deg), room 683.8 x 45.5 in; steer 14.5, jackknife 44.6; witness 0 cusp(s), length 14.07 m, min clearance 0.0457 m (margin 0.025), rot 0.0 deg, offset (0, 0), unit inch
name: pvdshift_7
units: {length: inch, angle: degree}
vehicle:
  wheelbase: 26.499999999999996
  length: 47.99999999999999
  width: 18.5
  rear_overhang: 9.0
  trailers:
    - {hitch_offset: 9.0, hitch_to_axle: 33.0, length: 39.0, width: 22.5}
    - {hitch_offset: 5.39516775495226, hitch_to_axle: 33.0, length: 39.0, width: 22.5}
start: {x: 0.0, y: 0.0, steer: 0.0, heading: [0.0, 0.0, 0.0]}
goal:  {x: 552.7943540163985, y: 10.604937837194612, steer: 0.0, heading: [1.6399735076296259e-15, 7.257412736138202e-06, 0.00012284364356202008]}
limits: {steer: 14.507985025057291, jackknife: [44.60838807327716, 44.60838807327716]}
room: {polygon: [[-88.19449231756924, -15.338219244271789], [595.605577271417, -15.338219244271789], [595.605577271417, 30.11350387125739], [-88.19449231756924, 30.11350387125739]]}
planner: {clearance_margin: 1.0}
