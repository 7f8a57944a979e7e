# car + 3.2 m trailer (train 8.0 m) turning round (K-turn) in a street 11.95 m wide = 1.50 x train; steer 36.3, jackknife 71.4; witness 2 cusp(s), length 29.53 m, min clearance 0.0459 m (margin 0.030), rot 100.4 deg, offset (-10, -2), unit millimeter
name: tkturn_8
units: {length: millimeter, angle: degree}
vehicle:
  wheelbase: 2585.352239944559
  length: 4628.947356180026
  width: 1792.10450857547
  rear_overhang: 986.8784235277076
  trailers:
    - {hitch_offset: 1094.1238651055426, hitch_to_axle: 2528.6949314452436, length: 3231.5048840559357, width: 1462.563859423281}
start: {x: -9627.334733810487, y: -1924.3575584989235, steer: 0.0, heading: [100.40681003001906, 100.40681003001906]}
goal:  {x: -11123.988836944436, y: -16965.978496357366, steer: 0.0, heading: [280.4320944527583, 271.0235348174207]}
limits: {steer: 36.31983184502996, jackknife: [71.42614504700404]}
room: {polygon: [[-805.3424691194114, -20655.804953277184], [-5784.34303507243, 6454.487145013904], [-17539.286710971915, 4295.607004480902], [-12560.286145018898, -22814.685093810185]]}
planner: {clearance_margin: 30.0}
