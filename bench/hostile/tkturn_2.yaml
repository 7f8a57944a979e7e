# car + 2.4 m trailer (train 7.2 m) turning round (K-turn) in a street 10.76 m wide = 1.50 x train; steer 37.6, jackknife 71.5; witness 4 cusp(s), length 33.32 m, min clearance 0.0426 m (margin 0.030), rot -35.8 deg, offset (1000000, -1000000), unit meter
name: tkturn_2
units: {length: meter, angle: degree}
vehicle:
  wheelbase: 2.7725677781146825
  length: 4.705602980360899
  width: 1.889397911100666
  rear_overhang: 0.9042860782907065
  trailers:
    - {hitch_offset: 0.9625579193353896, hitch_to_axle: 1.8519572529980592, length: 2.4095042495389962, width: 1.798113191673633}
start: {x: 999999.7336336694, y: -1000000.3687240432, steer: 0.0, heading: [-35.84435492739916, -35.84435492739916]}
goal:  {x: 999990.360750314, y: -999989.4234244839, steer: 0.0, heading: [144.25348425821034, 141.20134209543875]}
limits: {steer: 37.61188488634458, jackknife: [71.54307407354965]}
room: {polygon: [[999980.5042981395, -999992.553314028], [1000003.5670955176, -1000009.2138839662], [1000009.8680343404, -1000000.4916568215], [999986.8052369623, -999983.8310868832]]}
planner: {clearance_margin: 0.03}
