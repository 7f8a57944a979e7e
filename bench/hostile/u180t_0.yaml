# car + 3.0 m trailer turning 180 deg by forward-reverse-forward in a box 13.2 x 11.2 m slid round the witness; steer 30.0, jackknife 79.3; witness 2 cusp(s), length 19.52 m, min clearance 0.0909 m (margin 0.050), rot -170.0 deg, offset (28, -31), unit centimeter
name: u180t_0
units: {length: centimeter, angle: degree}
vehicle:
  wheelbase: 282.31008681139417
  length: 472.3100868113942
  width: 185.0
  rear_overhang: 100.0
  trailers:
    - {hitch_offset: 109.10424856748682, hitch_to_axle: 222.65755269097093, length: 296.8767369212946, width: 148.66423566985455}
start: {x: 2788.7812182657813, y: -3057.3655091468045, steer: 0.0, heading: [-169.9669623422995, -169.9669623422995]}
goal:  {x: 3052.710457447857, y: -3828.367328245061, steer: 0.0, heading: [10.113779290033701, -5.494205176570605]}
limits: {steer: 30.003579221442955, jackknife: [79.33230064355814]}
room: {polygon: [[3281.5595141976755, -2857.724354271398], [1981.630027512192, -3087.7099392052432], [2177.389510385218, -4194.185913158771], [3477.3189970707017, -3964.2003282249257]]}
planner: {clearance_margin: 5.0}
