# hostile24 c5: 5-move turn of 162 deg in a pentagon room (scale 6.30 m, area 94.5 m2) just large enough for the witness (min scale x 1.012); rot -134.1 deg, offset (1000011, 1000048); witness 4 direction change(s)
name: room_7
units: {length: meter, angle: degree}
vehicle:
  wheelbase: 2.85820743546945
  length: 4.785416127172354
  width: 1.8670393480675316
  rear_overhang: 0.9786329401225068
  trailers: []
start: {x: 1000011.430126871, y: 1000047.129815264, steer: 0.0, heading: [27.279552749115705]}
goal:  {x: 1000011.1287261551, y: 1000047.5356978903, steer: 0.0, heading: [-134.085798834334]}
limits:
  steer: 32.98681752506659
room: {polygon: [[1000014.5845729436, 1000050.6396988839], [1000007.2665725122, 1000049.4798940701], [1000006.1082259398, 1000042.161662676], [1000012.7103288186, 1000038.7985517506], [1000017.9489993675, 1000044.038266285]]}
planner:
  clearance_margin: 0.07937717297340147
