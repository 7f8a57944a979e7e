# hostile24 c5: 3-point turn of 161 deg in a trapezoid room (scale 8.04 m, area 120.1 m2) just large enough for the witness (min scale x 1.014); rot 0.0 deg, offset (1000012, 1000003); witness 2 direction change(s)
name: room_3
units: {length: meter, angle: degree}
vehicle:
  wheelbase: 2.843795906733583
  length: 4.632562550405128
  width: 1.868954972380046
  rear_overhang: 0.8733935680301748
  trailers: []
start: {x: 1000013.3628297858, y: 1000004.8222609834, steer: 0.0, heading: [160.3446650649086]}
goal:  {x: 1000012.0557262889, y: 1000003.3327915025, steer: 0.0, heading: [0.0]}
limits:
  steer: 33.59582576424172
room: {polygon: [[1000006.5604120379, 1000001.2799253314], [1000022.570224132, 999999.8551165789], [1000019.8229016623, 1000009.7815858047], [1000011.0175050105, 1000010.5652306186]]}
planner:
  clearance_margin: 0.06493178269481245
