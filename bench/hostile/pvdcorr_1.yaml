# pv double trailer reversing straight (entry offset 4.8 in) into a dead-end corridor 26.6 in wide (widest body 22.5), 155 in long; steer 23.5, jackknife 59.2; witness 0 cusp(s), length 7.64 m, min clearance 0.0518 m (margin 0.025), rot 0.0 deg, offset (0, 0), unit inch
name: pvdcorr_1
units: {length: inch, angle: degree}
vehicle:
  wheelbase: 26.499999999999996
  length: 47.99999999999999
  width: 18.5
  rear_overhang: 9.0
  trailers:
    - {hitch_offset: 9.0, hitch_to_axle: 33.0, length: 39.0, width: 22.5}
    - {hitch_offset: 5.933178888418688, hitch_to_axle: 33.0, length: 39.0, width: 22.5}
start: {x: 300.31751602552924, y: 4.79989233250072, steer: 0.0, heading: [-1.5405811738338909e-15, 0.6597053250359188, 1.840712883803268]}
goal:  {x: 0.0, y: 0.0, steer: 0.0, heading: [0.0, 0.0, 0.0]}
limits: {steer: 23.507057897105454, jackknife: [59.24188196460647, 59.24188196460647]}
room: {polygon: [[-92.09823989543726, -35.20242844687757], [343.6635540044615, -35.20242844687757], [343.6635540044615, 39.87886783481785], [-92.09823989543726, 39.87886783481785]]}
obstacles:
  - {name: wall_r, polygon: [[-92.09823989543726, -35.20242844687757], [67.78626137534803, -35.20242844687757], [67.78626137534803, -13.288999527743425], [-92.09823989543726, -13.288999527743425]]}
  - {name: wall_l, polygon: [[-92.09823989543726, 13.288999527743425], [67.78626137534803, 13.288999527743425], [67.78626137534803, 39.87886783481785], [-92.09823989543726, 39.87886783481785]]}
planner: {clearance_margin: 1.0}
