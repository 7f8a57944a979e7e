# hostile24 c6: goal 3.3 cm straight ahead of the start, in a box just around the vehicle (+54 cm each side); rot 109.2 deg, offset (-45, -14); witness 0 direction change(s)
name: degen_10
units: {length: meter, angle: degree}
vehicle:
  wheelbase: 2.755232435021401
  length: 4.624134045346743
  width: 1.8302864192791501
  rear_overhang: 0.9941790103054586
  trailers: []
start: {x: -45.35341460373503, y: -14.467149173065067, steer: 0.0, heading: [109.24554646713017]}
goal:  {x: -45.36440472560354, y: -14.43567043632364, steer: 0.0, heading: [109.24554646713017]}
limits:
  steer: 34.69150022218718
room: {polygon: [[-43.31202621605219, -15.621961389585811], [-45.35285130748948, -9.776476093127037], [-48.27329743257521, -10.796086857331073], [-46.23247234113792, -16.641572153789845]]}
planner:
  clearance_margin: 0.057565559382452
