# car + 2.1 m trailer (train 6.9 m) turning round (K-turn) in a street 11.43 m wide = 1.65 x train; steer 36.8, jackknife 59.5; witness 2 cusp(s), length 29.83 m, min clearance 0.0472 m (margin 0.030), rot 178.9 deg, offset (-46, -5), unit inch
name: tkturn_4
units: {length: inch, angle: degree}
vehicle:
  wheelbase: 115.30799024128434
  length: 185.01653673167357
  width: 73.81440326409493
  rear_overhang: 33.27917603034309
  trailers:
    - {hitch_offset: 38.21677277451168, hitch_to_axle: 66.4543274887391, length: 82.79378199328522, width: 56.22883018838768}
start: {x: -1797.7647539893521, y: -193.68365262695474, steer: 0.0, heading: [178.94608059700445, 178.94608059700445]}
goal:  {x: -1187.0231037143833, y: -347.76896703049704, steer: 0.0, heading: [359.0166151100252, 357.77091580356876]}
limits: {steer: 36.77120410434868, jackknife: [59.489342427155506]}
room: {polygon: [[-993.481349987793, 1.7455860547998732], [-2102.25532013893, 22.14307821530321], [-2110.5329434844025, -427.8148493551796], [-1001.7589733332655, -448.21234151568297]]}
planner: {clearance_margin: 1.1811023622047243}
