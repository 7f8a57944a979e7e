# pv double trailer reversing straight (entry offset 2.2 in) into a dead-end corridor 27.7 in wide (widest body 22.5), 155 in long; steer 15.0, jackknife 55.3; witness 0 cusp(s), length 7.53 m, min clearance 0.0568 m (margin 0.025), rot 0.0 deg, offset (0, 0), unit inch
name: pvdcorr_3
units: {length: inch, angle: degree}
vehicle:
  wheelbase: 26.499999999999996
  length: 47.99999999999999
  width: 18.5
  rear_overhang: 9.0
  trailers:
    - {hitch_offset: 9.0, hitch_to_axle: 33.0, length: 39.0, width: 22.5}
    - {hitch_offset: 5.971546063140694, hitch_to_axle: 33.0, length: 39.0, width: 22.5}
start: {x: 296.3210369647547, y: 2.216320573427331, steer: 0.0, heading: [-1.2424041724466862e-16, 0.3594662212708422, 0.9341957173610931]}
goal:  {x: 0.0, y: 0.0, steer: 0.0, heading: [0.0, 0.0, 0.0]}
limits: {steer: 14.968954122294473, jackknife: [55.291004411844504, 55.291004411844504]}
room: {polygon: [[-89.20825111814183, -26.769789523845258], [342.70412070840916, -26.769789523845258], [342.70412070840916, 40.467744341231246], [-89.20825111814183, 40.467744341231246]]}
obstacles:
  - {name: wall_r, polygon: [[-89.20825111814183, -26.769789523845258], [67.61463118566, -26.769789523845258], [67.61463118566, -13.834119257307659], [-89.20825111814183, -13.834119257307659]]}
  - {name: wall_l, polygon: [[-89.20825111814183, 13.834119257307659], [67.61463118566, 13.834119257307659], [67.61463118566, 40.467744341231246], [-89.20825111814183, 40.467744341231246]]}
planner: {clearance_margin: 1.0}
