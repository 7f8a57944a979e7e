# hostile24 c6: goal = start position, heading +20.4 deg, in a box just large enough for a 4-move witness; rot 104.4 deg, offset (1000033, 1000045); witness 3 direction change(s)
name: degen_7
units: {length: meter, angle: degree}
vehicle:
  wheelbase: 2.80737189670393
  length: 4.683985492140288
  width: 1.8807820567087936
  rear_overhang: 0.9410073584395396
  trailers: []
start: {x: 1000033.4932057558, y: 1000045.0775493402, steer: 0.0, heading: [104.4417247190042]}
goal:  {x: 1000033.4932057558, y: 1000045.0775493402, steer: 0.0, heading: [124.82039018843106]}
limits:
  steer: 36.28205751998643
room: {polygon: [[1000035.1132999737, 1000043.9234009201], [1000033.6908673365, 1000049.4467087392], [1000030.2648196772, 1000048.564389273], [1000031.6872523144, 1000043.0410814539]]}
planner:
  clearance_margin: 0.041882261337234994
