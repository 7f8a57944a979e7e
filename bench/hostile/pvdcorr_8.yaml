# pv double trailer reversing straight (entry offset 3.3 in) into a dead-end corridor 30.1 in wide (widest body 22.5), 188 in long; steer 22.9, jackknife 48.4; witness 0 cusp(s), length 7.89 m, min clearance 0.0645 m (margin 0.025), rot 0.0 deg, offset (0, 0), unit inch
name: pvdcorr_8
units: {length: inch, angle: degree}
vehicle:
  wheelbase: 26.499999999999996
  length: 47.99999999999999
  width: 18.5
  rear_overhang: 9.0
  trailers:
    - {hitch_offset: 9.0, hitch_to_axle: 33.0, length: 39.0, width: 22.5}
    - {hitch_offset: 5.844333274234722, hitch_to_axle: 33.0, length: 39.0, width: 22.5}
start: {x: 310.348917843962, y: -3.3265436026894353, steer: 0.0, heading: [-4.721135855297407e-16, -0.5130186256645036, -1.3495959373066633]}
goal:  {x: 0.0, y: 0.0, steer: 0.0, heading: [0.0, 0.0, 0.0]}
limits: {steer: 22.926631321786218, jackknife: [48.35347720077428, 48.35347720077428]}
room: {polygon: [[-91.76177288036523, -37.60532764344857], [351.8863266473838, -37.60532764344857], [351.8863266473838, 42.1431557582687], [-91.76177288036523, 42.1431557582687]]}
obstacles:
  - {name: wall_r, polygon: [[-91.76177288036523, -37.60532764344857], [101.57531307890932, -37.60532764344857], [101.57531307890932, -15.069545955250584], [-91.76177288036523, -15.069545955250584]]}
  - {name: wall_l, polygon: [[-91.76177288036523, 15.069545955250584], [101.57531307890932, 15.069545955250584], [101.57531307890932, 42.1431557582687], [-91.76177288036523, 42.1431557582687]]}
planner: {clearance_margin: 1.0}
