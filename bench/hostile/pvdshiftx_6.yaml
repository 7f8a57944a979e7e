# pv double trailer shifted 13.8 in sideways at the same x (-0.4 in off), ends aligned within 0.90 deg, room 343.3 x 47.1 in; steer 17.3, jackknife 58.5; witness 1 cusp(s), length 10.82 m, min clearance 0.0615 m (margin 0.025), rot 0.0 deg, offset (0, 0), unit inch
name: pvdshiftx_6
units: {length: inch, angle: degree}
vehicle:
  wheelbase: 26.499999999999996
  length: 47.99999999999999
  width: 18.5
  rear_overhang: 9.0
  trailers:
    - {hitch_offset: 9.0, hitch_to_axle: 33.0, length: 39.0, width: 22.5}
    - {hitch_offset: 5.9887403497904215, hitch_to_axle: 33.0, length: 39.0, width: 22.5}
start: {x: 0.0, y: 0.0, steer: 0.0, heading: [0.0, 0.0, 0.0]}
goal:  {x: -0.3724645873398073, y: 13.803367071575833, steer: 0.0, heading: [2.2860236773019026e-15, 0.15856530321965454, 0.8996699127143588]}
limits: {steer: 17.282545218276287, jackknife: [58.54977345784071, 58.54977345784071]}
room: {polygon: [[-301.80694116812134, -14.0963456862072], [41.53140776640643, -14.0963456862072], [41.53140776640643, 32.9803725669691], [-301.80694116812134, 32.9803725669691]]}
planner: {clearance_margin: 1.0}
