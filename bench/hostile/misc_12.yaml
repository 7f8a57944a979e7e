# hostile24 c7: the same scenario scaled x 8 (a 22 m wheelbase vehicle) of room_3.yaml; witness 2 direction change(s)
name: misc_12
units: {length: meter, angle: degree}
vehicle:
  wheelbase: 22.750367253868664
  length: 37.06050040324102
  width: 14.951639779040368
  rear_overhang: 6.987148544241398
  trailers: []
start:
  x: 8000106.902638286
  y: 8000038.578087867
  steer: 0.0
  heading: [160.3446650649086]
goal:
  x: 8000096.4458103115
  y: 8000026.66233202
  steer: 0.0
  heading: [0.0]
limits: {steer: 33.59582576424172}
room:
  polygon:
  - [8000052.483296303, 8000010.239402651]
  - [8000180.561793056, 7999998.840932631]
  - [8000158.583213299, 8000078.252686437]
  - [8000088.140040084, 8000084.521844949]
planner: {clearance_margin: 0.5194542615584996}
