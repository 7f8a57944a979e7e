# train starting jackknifed at 84% of its 61 deg limit (1 trailer(s)), unfolds forward in a box slid round the witness and backs 5.5 m; steer 30.2; witness 1 cusp(s), length 30.38 m, min clearance 0.1253 m (margin 0.050), rot 63.1 deg, offset (9, -27), unit meter
name: jkstart_3
units: {length: meter, angle: degree}
vehicle:
  wheelbase: 2.8925020584913606
  length: 4.79250205849136
  width: 1.85
  rear_overhang: 1.0
  trailers:
    - {hitch_offset: 1.2, hitch_to_axle: 2.6419520854663565, length: 3.522602780621809, width: 1.9902948220688268}
start: {x: 8.838359681701249, y: -27.17896997186774, steer: 0.0, heading: [63.13055184294099, 12.30357556766384]}
goal:  {x: 22.550133316147843, y: -14.095842567713483, steer: 0.0, heading: [60.23580595967418, 54.72685435165882]}
limits: {steer: 30.239064031762382, jackknife: [60.55180666594373]}
room: {polygon: [[13.967774810783817, -34.62278237889459], [28.305830063366706, -6.323542048836251], [18.024559820514202, -1.1144474198126335], [3.6865045679313164, -29.413687749870974]]}
planner: {clearance_margin: 0.05}
