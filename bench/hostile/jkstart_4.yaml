# train starting jackknifed at 89% of its 53 deg limit (2 trailer(s)), unfolds forward in a box slid round the witness and backs 7.5 m; steer 33.1; witness 1 cusp(s), length 38.82 m, min clearance 0.1100 m (margin 0.050), rot -1.7 deg, offset (-32, 1), unit centimeter
name: jkstart_4
units: {length: centimeter, angle: degree}
vehicle:
  wheelbase: 274.1202553290024
  length: 464.12025532900236
  width: 185.0
  rear_overhang: 100.0
  trailers:
    - {hitch_offset: 120.0, hitch_to_axle: 289.2343443490681, length: 385.64579246542417, width: 167.86539084068536}
    - {hitch_offset: 58.60336238145554, hitch_to_axle: 224.17040246900294, length: 298.8938699586706, width: 199.4480296713882}
start: {x: -3171.7128531062876, y: 139.17018670802008, steer: 0.0, heading: [-1.6581532767312062, -48.887479040268595, -74.58091646553542]}
goal:  {x: -935.9452812129467, y: -535.0475909760261, steer: 0.0, heading: [-3.3257674951436726, -5.050124429191636, -8.96353975637602]}
limits: {steer: 33.131675597656155, jackknife: [53.11183379324778, 40.22678338561043]}
room: {polygon: [[-3743.4460858936654, -593.0157695471229], [202.5093946575233, -707.2445372845983], [241.29149764239236, 632.4569656866081], [-3704.663982908796, 746.6857334240837]]}
planner: {clearance_margin: 5.0}
