# copy of tkturn_4 in millimetres moved by (-3000000000, 2000000000) mm; original: car + 2.1 m trailer (train 6.9 m) turning round (K-turn) in a street 11.43 m wide = 1.65 x train; steer 36.8, jackknife 59.5; witness 2 cusp(s), length 29.83 m, min clearance 0.0472 m (margin 0.030)
name: farmm_11
units: {length: millimeter, angle: degree}
vehicle:
  wheelbase: 2928.822952128622
  length: 4699.420032984508
  width: 1874.8858429080112
  rear_overhang: 845.2910711707144
  trailers:
  - {hitch_offset: 970.7060284725967, hitch_to_axle: 1687.939918213973, length: 2102.9620626294445, width: 1428.2122867850471}
start:
  x: -3000045663.2247515
  y: 1999995080.4352233
  steer: 0.0
  heading: [178.94608059700445, 178.94608059700445]
goal:
  x: -3000030150.386834
  y: 1999991166.6682374
  steer: 0.0
  heading: [359.0166151100252, 357.77091580356876]
limits:
  steer: 36.77120410434868
  jackknife: [59.489342427155506]
room:
  polygon:
  - [-3000025234.4262896, 2000000044.3378859]
  - [-3000053397.2851315, 2000000562.4341867]
  - [-3000053607.5367646, 1999989133.5028265]
  - [-3000025444.6779227, 1999988615.4065256]
planner: {clearance_margin: 29.999999999999996}
