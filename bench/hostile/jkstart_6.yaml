# train starting jackknifed at 83% of its 59 deg limit (2 trailer(s)), unfolds forward in a box slid round the witness and backs 5.1 m; steer 34.6; witness 1 cusp(s), length 36.11 m, min clearance 0.1276 m (margin 0.050), rot -48.0 deg, offset (26, -47), unit meter
name: jkstart_6
units: {length: meter, angle: degree}
vehicle:
  wheelbase: 2.9283451079419858
  length: 4.828345107941986
  width: 1.85
  rear_overhang: 1.0
  trailers:
    - {hitch_offset: 1.2, hitch_to_axle: 2.5318627657311037, length: 3.3758170209748046, width: 1.7765787398415154}
    - {hitch_offset: 0.32976815438754026, hitch_to_axle: 2.666065854642558, length: 3.554754472856744, width: 1.8293878019805365}
start: {x: 25.868209092872235, y: -47.252565010640545, steer: 0.0, heading: [-48.029185158640395, -97.14513544331824, -113.63730897121349]}
goal:  {x: 35.90296542147458, y: -70.2737084787891, steer: 0.0, heading: [-51.03616741265616, -51.679048027953264, -54.67720711420018]}
limits: {steer: 34.61567984855606, jackknife: [59.38678533545655, 48.68651866162489]}
room: {polygon: [[15.123320722690227, -49.447242083789035], [40.95392745716604, -78.16444062172737], [52.38699852146183, -67.88059757767182], [26.55639178698602, -39.163399039733484]]}
planner: {clearance_margin: 0.05}
