# car + 3.0 m trailer turning 180 deg by forward-reverse-forward in a box 14.9 x 10.2 m slid round the witness; steer 35.9, jackknife 79.2; witness 2 cusp(s), length 19.92 m, min clearance 0.0999 m (margin 0.050), rot -29.6 deg, offset (-999925, 1000000), unit meter
name: u180t_8
units: {length: meter, angle: degree}
vehicle:
  wheelbase: 2.855306583629842
  length: 4.755306583629842
  width: 1.85
  rear_overhang: 1.0
  trailers:
    - {hitch_offset: 1.0430288285715352, hitch_to_axle: 2.238296086425474, length: 2.9843947819006322, width: 1.776962294919242}
start: {x: -999924.6726530123, y: 1000000.0, steer: 0.0, heading: [-29.637223946848177, -29.637223946848177]}
goal:  {x: -999923.786945504, y: 1000007.0457707272, steer: 0.0, heading: [150.4225428604211, 144.15090125832046]}
limits: {steer: 35.93195014124291, jackknife: [79.24300586999745]}
room: {polygon: [[-999930.9651394443, 1000002.2268910467], [-999917.9980628815, 999994.8494190571], [-999912.9686812231, 1000003.6893546231], [-999925.9357577859, 1000011.0668266127]]}
planner: {clearance_margin: 0.05}
