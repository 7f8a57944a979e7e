# hostile24 c6: goal = start position, heading +25.1 deg, in a box just large enough for a 4-move witness; rot -28.0 deg, offset (20, 49); witness 3 direction change(s)
name: degen_5
units: {length: meter, angle: degree}
vehicle:
  wheelbase: 2.797661717039435
  length: 4.656512214771187
  width: 1.852310960703595
  rear_overhang: 0.8962290805124435
  trailers: []
start: {x: 20.334913705069255, y: 49.07825706459377, steer: 0.0, heading: [-27.989140360237535]}
goal:  {x: 20.334913705069255, y: 49.07825706459377, steer: 0.0, heading: [-2.867574327171485]}
limits:
  steer: 34.9043857736743
room: {polygon: [[18.304681402713104, 48.681515195717274], [23.462668889054783, 45.94021849088977], [25.256431436043794, 49.315338285308336], [20.098443949702116, 52.05663499013584]]}
planner:
  clearance_margin: 0.047571270401468496
