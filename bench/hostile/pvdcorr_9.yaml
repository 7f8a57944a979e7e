# pv double trailer reversing straight (entry offset 2.0 in) into a dead-end corridor 30.2 in wide (widest body 22.5), 154 in long; steer 18.9, jackknife 63.8; witness 0 cusp(s), length 7.76 m, min clearance 0.0886 m (margin 0.025), rot 0.0 deg, offset (0, 0), unit inch
name: pvdcorr_9
units: {length: inch, angle: degree}
vehicle:
  wheelbase: 26.499999999999996
  length: 47.99999999999999
  width: 18.5
  rear_overhang: 9.0
  trailers:
    - {hitch_offset: 9.0, hitch_to_axle: 33.0, length: 39.0, width: 22.5}
    - {hitch_offset: 5.190664271363809, hitch_to_axle: 33.0, length: 39.0, width: 22.5}
start: {x: 305.41199004020444, y: -1.9797705937911694, steer: 0.0, heading: [-2.7332891793827095e-16, -0.1729721951297538, -0.5682899485399496]}
goal:  {x: 0.0, y: 0.0, steer: 0.0, heading: [0.0, 0.0, 0.0]}
limits: {steer: 18.87368223768089, jackknife: [63.83412147618583, 63.83412147618583]}
room: {polygon: [[-89.67871232742033, -40.607363329512076], [352.8816838655793, -40.607363329512076], [352.8816838655793, 36.35142420081634], [-89.67871232742033, 36.35142420081634]]}
obstacles:
  - {name: wall_r, polygon: [[-89.67871232742033, -40.607363329512076], [68.21839852754671, -40.607363329512076], [68.21839852754671, -15.116293284888524], [-89.67871232742033, -15.116293284888524]]}
  - {name: wall_l, polygon: [[-89.67871232742033, 15.116293284888524], [68.21839852754671, 15.116293284888524], [68.21839852754671, 36.35142420081634], [-89.67871232742033, 36.35142420081634]]}
planner: {clearance_margin: 1.0}
