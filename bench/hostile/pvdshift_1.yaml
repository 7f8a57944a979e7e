# pv double trailer lateral shift 8.5 in driving reverse (start and goal aligned to <0.1 deg), room 832.6 x 41.0 in; steer 10.7, jackknife 62.5; witness 0 cusp(s), length 17.80 m, min clearance 0.0693 m (margin 0.025), rot 0.0 deg, offset (0, 0), unit inch
name: pvdshift_1
units: {length: inch, angle: degree}
vehicle:
  wheelbase: 26.499999999999996
  length: 47.99999999999999
  width: 18.5
  rear_overhang: 9.0
  trailers:
    - {hitch_offset: 9.0, hitch_to_axle: 33.0, length: 39.0, width: 22.5}
    - {hitch_offset: 5.446236099971685, hitch_to_axle: 33.0, length: 39.0, width: 22.5}
start: {x: 700.1596416912379, y: -8.452598363458504, steer: 0.0, heading: [-6.460501696722769e-16, -9.375718246466017e-08, -2.037088484852852e-06]}
goal:  {x: 0.0, y: 0.0, steer: 0.0, heading: [0.0, 0.0, 0.0]}
limits: {steer: 10.668211115813115, jackknife: [62.511763161842424, 62.511763161842424]}
room: {polygon: [[-90.70613473481531, -26.09463098364213], [741.8891536774601, -26.09463098364213], [741.8891536774601, 14.866360827613141], [-90.70613473481531, 14.866360827613141]]}
planner: {clearance_margin: 1.0}
