# pv double trailer reversing straight (entry offset 3.5 in) into a dead-end corridor 31.3 in wide (widest body 22.5), 195 in long; steer 10.0, jackknife 62.7; witness 0 cusp(s), length 9.01 m, min clearance 0.0806 m (margin 0.025), rot 0.0 deg, offset (0, 0), unit inch
name: pvdcorr_4
units: {length: inch, angle: degree}
vehicle:
  wheelbase: 26.499999999999996
  length: 47.99999999999999
  width: 18.5
  rear_overhang: 9.0
  trailers:
    - {hitch_offset: 9.0, hitch_to_axle: 33.0, length: 39.0, width: 22.5}
    - {hitch_offset: 5.104084870603698, hitch_to_axle: 33.0, length: 39.0, width: 22.5}
start: {x: 354.75953137099066, y: -3.5476125116773427, steer: 0.0, heading: [0.0, -0.33260910246413117, -1.0409606430780687]}
goal:  {x: 0.0, y: 0.0, steer: 0.0, heading: [0.0, 0.0, 0.0]}
limits: {steer: 10.005063379299914, jackknife: [62.65976774133446, 62.65976774133446]}
room: {polygon: [[-89.27824347754634, -30.581601783149775], [400.7791183015583, -30.581601783149775], [400.7791183015583, 37.41495910500025], [-89.27824347754634, 37.41495910500025]]}
obstacles:
  - {name: wall_r, polygon: [[-89.27824347754634, -30.581601783149775], [108.92575537704911, -30.581601783149775], [108.92575537704911, -15.654611615806798], [-89.27824347754634, -15.654611615806798]]}
  - {name: wall_l, polygon: [[-89.27824347754634, 15.654611615806798], [108.92575537704911, 15.654611615806798], [108.92575537704911, 37.41495910500025], [-89.27824347754634, 37.41495910500025]]}
planner: {clearance_margin: 1.0}
