# hostile24 c5: 5-move turn of 175 deg in a triangle room (scale 9.00 m, area 105.3 m2) just large enough for the witness (min scale x 1.030); rot -179.9 deg, offset (-21, -38); witness 4 direction change(s)
name: room_1
units: {length: meter, angle: degree}
vehicle:
  wheelbase: 2.739879218254655
  length: 4.580293312955468
  width: 1.8352011829852903
  rear_overhang: 0.9870552977561495
  trailers: []
start: {x: -20.66979144663448, y: -38.592965420726465, steer: 0.0, heading: [-5.528281020143582]}
goal:  {x: -20.66327903046634, y: -38.45570844091456, steer: 0.0, heading: [-179.90465708454073]}
limits:
  steer: 37.47178039509812
room: {polygon: [[-29.212943627984824, -33.59202171384445], [-24.64149241943916, -48.49938261490865], [-14.01706478000752, -37.08670928561494]]}
planner:
  clearance_margin: 0.09810085321812682
