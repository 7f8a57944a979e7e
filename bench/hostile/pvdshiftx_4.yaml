# pv double trailer shifted 11.9 in sideways at the same x (1.5 in off), ends aligned within 0.59 deg, room 352.4 x 45.2 in; steer 18.6, jackknife 61.8; witness 1 cusp(s), length 11.25 m, min clearance 0.0570 m (margin 0.025), rot 0.0 deg, offset (0, 0), unit inch
name: pvdshiftx_4
units: {length: inch, angle: degree}
vehicle:
  wheelbase: 26.499999999999996
  length: 47.99999999999999
  width: 18.5
  rear_overhang: 9.0
  trailers:
    - {hitch_offset: 9.0, hitch_to_axle: 33.0, length: 39.0, width: 22.5}
    - {hitch_offset: 5.074672076616804, hitch_to_axle: 33.0, length: 39.0, width: 22.5}
start: {x: -1.4523110264486578, y: -11.888811613613766, steer: 0.0, heading: [1.4908850069360234e-15, -0.10012509747721506, -0.5939355413299363]}
goal:  {x: 0.0, y: 0.0, steer: 0.0, heading: [0.0, 0.0, 0.0]}
limits: {steer: 18.644057539706658, jackknife: [61.78303758584768, 61.78303758584768]}
room: {polygon: [[-310.09588879934745, -30.229850010203958], [42.29363558437509, -30.229850010203958], [42.29363558437509, 14.972487051988063], [-310.09588879934745, 14.972487051988063]]}
planner: {clearance_margin: 1.0}
