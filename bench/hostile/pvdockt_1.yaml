# pv tight dock (room and dock just large enough for one arc): CATmobile + trailer (len 32.4 in, M 8.6, L 26.5, w 20.3) backs into a 24.6 in dock; steer 14.4, jackknife 47.2, triangle obstacle; witness 0 cusp(s), length 7.88 m, min clearance 0.0412 m (margin 0.025), rot 0.0 deg, offset (0, 0), unit inch
name: pvdockt_1
units: {length: inch, angle: degree}
vehicle:
  wheelbase: 26.499999999999996
  length: 47.99999999999999
  width: 18.5
  rear_overhang: 9.0
  trailers:
    - {hitch_offset: 8.595584520707654, hitch_to_axle: 26.485692552483986, length: 32.39637446169768, width: 20.254688372674337}
start: {x: -227.36809692654757, y: 156.64109750986518, steer: 0.0, heading: [180.00000000000267, 179.33243208397306]}
goal:  {x: -22.499772658091818, y: 0.0, steer: 0.0, heading: [90.0, 90.0]}
limits: {steer: 14.408980766648352, jackknife: [47.181524126135855]}
room: {polygon: [[-267.9887144509046, -43.38629933933233], [-10.20449174063601, -43.38629933933233], [-10.20449174063601, 173.818774106522], [-267.9887144509046, 173.818774106522]]}
obstacles:
  - {name: left_dock, polygon: [[-267.9887144509046, -43.38629933933233], [-34.819524150317555, -43.38629933933233], [-34.819524150317555, -8.789914850029017], [-267.9887144509046, -8.789914850029017]]}
  - {name: right_dock, polygon: [[-10.180021165866082, -43.38629933933233], [-10.20449174063601, -43.38629933933233], [-10.20449174063601, -8.789914850029017], [-10.180021165866082, -8.789914850029017]]}
  - {name: triangle, polygon: [[-67.89559325879313, 0.0], [-48.77249285385384, 0.0], [-66.074688837367, -18.653363865310908]]}
planner: {clearance_margin: 1.0}
