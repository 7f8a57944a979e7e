# train starting jackknifed at 90% of its 68 deg limit (2 trailer(s)), unfolds forward in a box slid round the witness and backs 4.3 m; steer 30.1; witness 1 cusp(s), length 29.60 m, min clearance 0.1392 m (margin 0.050), rot 178.4 deg, offset (-45, -48), unit meter
name: jkstart_5
units: {length: meter, angle: degree}
vehicle:
  wheelbase: 2.7049826096014526
  length: 4.604982609601453
  width: 1.85
  rear_overhang: 1.0
  trailers:
    - {hitch_offset: 1.2, hitch_to_axle: 1.9424650992109669, length: 2.5899534656146224, width: 1.912990484413574}
    - {hitch_offset: 0.5060322394778851, hitch_to_axle: 2.0116846573390266, length: 2.6822462097853688, width: 1.797849509691316}
start: {x: -44.549441816231564, y: -47.65676501845972, steer: 0.0, heading: [178.4154572803881, 117.93396406285959, 99.32513878411575]}
goal:  {x: -64.78516200214153, y: -42.77223351591702, steer: 0.0, heading: [173.70546572746412, 173.18803514474968, 171.01686594582767]}
limits: {steer: 30.080887195306133, jackknife: [67.53539413548697, 46.77353532250175]}
room: {polygon: [[-40.44741060678683, -41.70679965777709], [-72.96201586372707, -40.80736307956255], [-73.27282647920337, -52.043157483143176], [-40.75822122226314, -52.94259406135772]]}
planner: {clearance_margin: 0.05}
