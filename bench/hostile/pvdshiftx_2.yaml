# pv double trailer shifted 6.2 in sideways at the same x (-1.6 in off), ends aligned within 0.33 deg, room 344.6 x 38.2 in; steer 13.4, jackknife 64.7; witness 1 cusp(s), length 10.81 m, min clearance 0.0610 m (margin 0.025), rot 0.0 deg, offset (0, 0), unit inch
name: pvdshiftx_2
units: {length: inch, angle: degree}
vehicle:
  wheelbase: 26.499999999999996
  length: 47.99999999999999
  width: 18.5
  rear_overhang: 9.0
  trailers:
    - {hitch_offset: 9.0, hitch_to_axle: 33.0, length: 39.0, width: 22.5}
    - {hitch_offset: 5.407872743102601, hitch_to_axle: 33.0, length: 39.0, width: 22.5}
start: {x: 0.0, y: 0.0, steer: 0.0, heading: [0.0, 0.0, 0.0]}
goal:  {x: -1.6463438928396248, y: 6.226774391290223, steer: 0.0, heading: [1.0436195048552165e-15, 0.05660476570398967, 0.3345952566663609]}
limits: {steer: 13.398879799202327, jackknife: [64.72407116677343, 64.72407116677343]}
room: {polygon: [[-303.1663763559817, -14.15416613544787], [41.401128218521634, -14.15416613544787], [41.401128218521634, 24.00575348614812], [-303.1663763559817, 24.00575348614812]]}
planner: {clearance_margin: 1.0}
