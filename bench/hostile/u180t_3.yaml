# car + 2.2 m trailer turning 180 deg by forward-reverse-forward in a box 14.5 x 10.0 m slid round the witness; steer 34.5, jackknife 77.4; witness 2 cusp(s), length 19.65 m, min clearance 0.1097 m (margin 0.050), rot 117.2 deg, offset (-19, -48), unit meter
name: u180t_3
units: {length: meter, angle: degree}
vehicle:
  wheelbase: 2.6302016125850565
  length: 4.530201612585056
  width: 1.85
  rear_overhang: 1.0
  trailers:
    - {hitch_offset: 1.231393507944592, hitch_to_axle: 1.66513145249274, length: 2.22017526999032, width: 1.6728134888206987}
start: {x: -19.304428556548526, y: -47.549754749805906, steer: 0.0, heading: [117.22785564962955, 117.22785564962955]}
goal:  {x: -24.30235016238523, y: -52.16615538982264, steer: 0.0, heading: [297.3472079853606, 293.8452564877075]}
limits: {steer: 34.511815109165724, jackknife: [77.39787823490752]}
room: {polygon: [[-15.76060604295348, -51.95478844235973], [-22.405815872958073, -39.04005647505969], [-31.308710487293226, -43.62099574321264], [-24.663500657288633, -56.535727710512674]]}
planner: {clearance_margin: 0.05}
