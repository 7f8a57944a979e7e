# hostile24 c5: tug + 2 carts forward loop of more than 200 deg in a scalene_triangle room (scale 8.06 m, area 113.0 m2) just large enough for the witness (min scale x 1.007); rot 61.1 deg, offset (-31, -16); witness 0 direction change(s)
name: room_4
units: {length: meter, angle: degree}
vehicle:
  wheelbase: 1.2
  length: 2.1
  width: 1.0
  rear_overhang: 0.4
  trailers:
    - {hitch_offset: 0.6, hitch_to_axle: 1.8, length: 2.4, width: 1.1}
    - {hitch_offset: 0.7, hitch_to_axle: 1.8, length: 2.4, width: 1.1}
start: {x: -36.11735194442404, y: -17.338274895267904, steer: 0.0, heading: [276.8895844498906, 260.1467697234967, 205.88037565081092]}
goal:  {x: -31.48023554093886, y: -16.29900524753414, steer: 0.0, heading: [61.14912808176064, 61.14912808176064, 61.14912808176064]}
limits:
  steer: 40.0
  jackknife: [70.0, 70.0]
room: {polygon: [[-24.459060585624705, -13.966732900388243], [-40.87898312940813, -7.090539794094008], [-35.015335561743576, -23.30880790731283]]}
planner:
  clearance_margin: 0.07715706892335664
