# car + 2.1 m trailer turning 180 deg by forward-reverse-forward in a box 16.0 x 10.6 m slid round the witness; steer 33.9, jackknife 64.2; witness 2 cusp(s), length 19.45 m, min clearance 0.1054 m (margin 0.050), rot 149.1 deg, offset (-24, -38), unit meter
name: u180t_9
units: {length: meter, angle: degree}
vehicle:
  wheelbase: 2.635308560166183
  length: 4.5353085601661824
  width: 1.85
  rear_overhang: 1.0
  trailers:
    - {hitch_offset: 1.2677479443921034, hitch_to_axle: 1.6124933708589348, length: 2.1499911611452465, width: 1.6623972759669545}
start: {x: -24.23893640973558, y: -37.53321940134753, steer: 0.0, heading: [149.06352006365992, 149.06352006365992]}
goal:  {x: -23.571579479055202, y: -46.35883193473178, steer: 0.0, heading: [329.09971982232577, 327.8662108194267]}
limits: {steer: 33.932713660218354, jackknife: [64.24899352634212]}
room: {polygon: [[-16.092332333490067, -41.099091285525915], [-29.778464795969224, -32.89627036905283], [-35.23665053591125, -42.00307079811551], [-21.550518073432094, -50.205891714588596]]}
planner: {clearance_margin: 0.05}
