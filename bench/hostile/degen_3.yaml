# hostile24 c6: goal 4.0 cm straight behind the start, open 40 m box; rot 0.0 deg, offset (1000074, 1000059); witness 0 direction change(s)
name: degen_3
units: {length: meter, angle: degree}
vehicle:
  wheelbase: 1.2
  length: 2.1
  width: 1.0
  rear_overhang: 0.4
  trailers:
    - {hitch_offset: 0.6, hitch_to_axle: 1.8, length: 2.4, width: 1.1}
    - {hitch_offset: 0.7, hitch_to_axle: 1.8, length: 2.4, width: 1.1}
start: {x: 1000074.0080671415, y: 1000059.3931370884, steer: 0.0, heading: [0.0, 0.0, 0.0]}
goal:  {x: 1000073.9678619739, y: 1000059.3931370884, steer: 0.0, heading: [0.0, 0.0, 0.0]}
limits:
  steer: 40.0
  jackknife: [70.0, 70.0]
room: {polygon: [[1000054.0080671415, 1000039.3931370884], [1000094.0080671415, 1000039.3931370884], [1000094.0080671415, 1000079.3931370884], [1000054.0080671415, 1000079.3931370884]]}
planner:
  clearance_margin: 0.03785711171134775
