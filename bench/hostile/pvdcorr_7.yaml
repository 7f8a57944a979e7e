# pv double trailer reversing straight (entry offset 3.3 in) into a dead-end corridor 26.8 in wide (widest body 22.5), 255 in long; steer 17.1, jackknife 46.5; witness 0 cusp(s), length 10.38 m, min clearance 0.0543 m (margin 0.025), rot 0.0 deg, offset (0, 0), unit inch
name: pvdcorr_7
units: {length: inch, angle: degree}
vehicle:
  wheelbase: 26.499999999999996
  length: 47.99999999999999
  width: 18.5
  rear_overhang: 9.0
  trailers:
    - {hitch_offset: 9.0, hitch_to_axle: 33.056342816003706, length: 43.29346605633622, width: 22.5}
    - {hitch_offset: 9.867747240185345, hitch_to_axle: 32.2837859413608, length: 40.712878581617616, width: 22.5}
start: {x: 408.6929741312262, y: 3.2896402738685464, steer: 0.0, heading: [-5.218097524276082e-16, 0.3326386029773174, 1.1011588476652632]}
goal:  {x: 0.0, y: 0.0, steer: 0.0, heading: [0.0, 0.0, 0.0]}
limits: {steer: 17.13285993702253, jackknife: [46.496704174847416, 46.496704174847416]}
room: {polygon: [[-95.76790637911887, -38.96820422097443], [458.8361751171459, -38.96820422097443], [458.8361751171459, 44.20015598179909], [-95.76790637911887, 44.20015598179909]]}
obstacles:
  - {name: wall_r, polygon: [[-95.76790637911887, -38.96820422097443], [162.3209157754738, -38.96820422097443], [162.3209157754738, -13.389077054028375], [-95.76790637911887, -13.389077054028375]]}
  - {name: wall_l, polygon: [[-95.76790637911887, 13.389077054028375], [162.3209157754738, 13.389077054028375], [162.3209157754738, 44.20015598179909], [-95.76790637911887, 44.20015598179909]]}
planner: {clearance_margin: 1.0}
