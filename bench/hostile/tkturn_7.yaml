# car + 2.8 m trailer (train 7.9 m) turning round (K-turn) in a street 12.59 m wide = 1.60 x train; steer 36.7, jackknife 78.1; witness 12 cusp(s), length 86.61 m, min clearance 0.0625 m (margin 0.050), rot -81.0 deg, offset (-5, 28), unit meter
name: tkturn_7
units: {length: meter, angle: degree}
vehicle:
  wheelbase: 2.986146274854205
  length: 4.888809909904059
  width: 1.9009872208624756
  rear_overhang: 1.0290022499010627
  trailers:
    - {hitch_offset: 1.175853329579189, hitch_to_axle: 2.3723373944910358, length: 2.8327104797417277, width: 1.608425972352289}
start: {x: -6.835482510922627, y: 27.28261391894262, steer: 0.0, heading: [-80.95594338849762, -80.95594338849762]}
goal:  {x: -3.7326342427879746, y: 43.02513446661389, steer: 0.0, heading: [99.16158044868739, 94.06604344069768]}
limits: {steer: 36.65623776866897, jackknife: [78.13072233672014]}
room: {polygon: [[-14.499608338951827, 47.138793351772705], [-10.027141390026515, 19.040599987810513], [2.4057386015379967, 21.01957579319254], [-2.066728347387315, 49.11776915715474]]}
planner: {clearance_margin: 0.05}
