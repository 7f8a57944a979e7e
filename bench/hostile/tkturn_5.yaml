# car + 2.3 m trailer (train 6.8 m) turning round (K-turn) in a street 10.26 m wide = 1.50 x train; steer 35.7, jackknife 77.4; witness 6 cusp(s), length 41.98 m, min clearance 0.0460 m (margin 0.030), rot 0.0 deg, offset (10, 14), unit meter
name: tkturn_5
units: {length: meter, angle: degree}
vehicle:
  wheelbase: 2.6620404209260333
  length: 4.596645832766056
  width: 1.9193570696158242
  rear_overhang: 1.0348796555618904
  trailers:
    - {hitch_offset: 0.9740625150651929, hitch_to_axle: 1.8983935495628086, length: 2.3065799856510694, width: 1.4059785625040868}
start: {x: 10.032183661385993, y: 14.077502841058386, steer: 0.0, heading: [0.0, 0.0]}
goal:  {x: -7.161027326093642, y: 15.873602939431672, steer: 0.0, heading: [180.03440766818028, 179.31693039193726]}
limits: {steer: 35.74983673505022, jackknife: [77.4135494067]}
room: {polygon: [[-13.435781304198102, 9.289231747127815], [17.62679418451362, 9.289231747127815], [17.62679418451362, 19.552844764008455], [-13.435781304198102, 19.552844764008455]]}
planner: {clearance_margin: 0.03}
