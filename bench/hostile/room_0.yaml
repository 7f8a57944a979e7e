# hostile24 c5: 3-point turn of 166 deg in a hexagon room (scale 6.31 m, area 103.3 m2) just large enough for the witness (min scale x 1.022); rot 0.0 deg, offset (38, 27); witness 2 direction change(s)
name: room_0
units: {length: meter, angle: degree}
vehicle:
  wheelbase: 2.6733708496720094
  length: 4.5855576574468255
  width: 1.8521017265444333
  rear_overhang: 0.9956523229725353
  trailers: []
start: {x: 38.82360058998291, y: 28.69304333494076, steer: 0.0, heading: [165.32058019763704]}
goal:  {x: 37.59336934545334, y: 27.37624113678713, steer: 0.0, heading: [0.0]}
limits:
  steer: 33.07534988602136
room: {polygon: [[45.67053796767165, 32.766108261678305], [40.04554085560039, 35.61785731297982], [34.76335517591948, 32.172341443362775], [35.10616660830981, 25.8750765224442], [40.73116372038107, 23.02332747114268], [46.01334940006199, 26.468843340759733]]}
planner:
  clearance_margin: 0.0596993184451253
