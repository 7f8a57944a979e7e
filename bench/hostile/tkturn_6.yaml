# car + 3.4 m trailer (train 8.4 m) turning round (K-turn) in a street 13.47 m wide = 1.60 x train; steer 34.1, jackknife 71.0; witness 12 cusp(s), length 98.95 m, min clearance 0.0625 m (margin 0.050), rot 94.2 deg, offset (14, -43), unit meter
name: tkturn_6
units: {length: meter, angle: degree}
vehicle:
  wheelbase: 2.721288022908008
  length: 4.725970851151167
  width: 1.7739403099180033
  rear_overhang: 0.9160236343824998
  trailers:
    - {hitch_offset: 1.2400205172090557, hitch_to_axle: 2.5119922980744103, length: 3.3677991435581998, width: 1.6711652589103902}
start: {x: 15.128910071827402, y: -43.298030424101846, steer: 0.0, heading: [94.23872819262442, 94.23872819262442]}
goal:  {x: 10.864725393497775, y: -61.33707688762804, steer: 0.0, heading: [274.3276305783993, 271.4734609108767]}
limits: {steer: 34.09606956909707, jackknife: [71.00719511358352]}
room: {polygon: [[22.119301810448263, -65.15246120134547], [19.913311145925974, -35.388041337057416], [6.4817237218068, -36.383523748689186], [8.687714386329086, -66.14794361297724]]}
planner: {clearance_margin: 0.05}
