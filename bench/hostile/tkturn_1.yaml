# car + 3.4 m trailer (train 8.4 m) turning round (K-turn) in a street 12.97 m wide = 1.55 x train; steer 37.9, jackknife 63.9; witness 2 cusp(s), length 32.50 m, min clearance 0.0637 m (margin 0.050), rot 0.0 deg, offset (19, -6), unit meter
name: tkturn_1
units: {length: meter, angle: degree}
vehicle:
  wheelbase: 2.6040381900106744
  length: 4.599449462572048
  width: 1.8772726539477451
  rear_overhang: 0.8849463089630873
  trailers:
    - {hitch_offset: 1.2070086420694934, hitch_to_axle: 2.5896401618867366, length: 3.447765918328308, width: 1.542593754112574}
start: {x: 19.301832598244246, y: -7.702168423251423, steer: 0.0, heading: [0.0, 0.0]}
goal:  {x: 5.560590756187377, y: -2.2467685448826096, steer: 0.0, heading: [180.13310530976142, 169.55515500999732]}
limits: {steer: 37.923835814488406, jackknife: [63.90343628934943]}
room: {polygon: [[1.2455656345343407, -12.752896367412283], [25.74764935082304, -12.752896367412283], [25.74764935082304, 0.21948408929819951], [1.2455656345343407, 0.21948408929819951]]}
planner: {clearance_margin: 0.05}
