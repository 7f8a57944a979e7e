# copy of u180t_3 in millimetres moved by (-3000000000, 2000000000) mm; original: car + 2.2 m trailer turning 180 deg by forward-reverse-forward in a box 14.5 x 10.0 m slid round the witness; steer 34.5, jackknife 77.4; witness 2 cusp(s), length 19.65 m, min clearance 0.1097 m (m
name: farmm_5
units: {length: millimeter, angle: degree}
vehicle:
  wheelbase: 2630.2016125850564
  length: 4530.201612585056
  width: 1850.0
  rear_overhang: 1000.0
  trailers:
  - {hitch_offset: 1231.3935079445919, hitch_to_axle: 1665.13145249274, length: 2220.17526999032, width: 1672.8134888206987}
start:
  x: -3000019304.4285564
  y: 1999952450.2452502
  steer: 0.0
  heading: [117.22785564962955, 117.22785564962955]
goal:
  x: -3000024302.3501625
  y: 1999947833.8446102
  steer: 0.0
  heading: [297.3472079853606, 293.8452564877075]
limits:
  steer: 34.511815109165724
  jackknife: [77.39787823490752]
room:
  polygon:
  - [-3000015760.606043, 1999948045.2115576]
  - [-3000022405.815873, 1999960959.9435248]
  - [-3000031308.7104874, 1999956379.0042567]
  - [-3000024663.500657, 1999943464.2722895]
planner: {clearance_margin: 50.0}
