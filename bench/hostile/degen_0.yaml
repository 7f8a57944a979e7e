# hostile24 c6: goal 3.5 cm straight ahead of the start, open 40 m box; rot 0.0 deg, offset (22, -8); witness 0 direction change(s)
name: degen_0
units: {length: meter, angle: degree}
vehicle:
  wheelbase: 2.726108132821029
  length: 4.519193283999527
  width: 1.8954914760642336
  rear_overhang: 0.8987952870985219
  trailers: []
start: {x: 21.603437179918316, y: -8.187875434195547, steer: 0.0, heading: [0.0]}
goal:  {x: 21.638849305352526, y: -8.187875434195547, steer: 0.0, heading: [0.0]}
limits:
  steer: 34.56779599527801
room: {polygon: [[1.6034371799183162, -28.187875434195547], [41.603437179918316, -28.187875434195547], [41.603437179918316, 11.812124565804453], [1.6034371799183162, 11.812124565804453]]}
planner:
  clearance_margin: 0.053967507643330415
