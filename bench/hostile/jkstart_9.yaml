# train starting jackknifed at 81% of its 46 deg limit (1 trailer(s)), unfolds forward in a box slid round the witness and backs 7.1 m; steer 31.4; witness 1 cusp(s), length 29.88 m, min clearance 0.0952 m (margin 0.050), rot -176.5 deg, offset (-29, -2), unit meter
name: jkstart_9
units: {length: meter, angle: degree}
vehicle:
  wheelbase: 2.687149611737063
  length: 4.587149611737063
  width: 1.85
  rear_overhang: 1.0
  trailers:
    - {hitch_offset: 1.2, hitch_to_axle: 2.4545036201513337, length: 3.2726714935351113, width: 1.908743821542183}
start: {x: -28.58216974601898, y: -1.5113899401963948, steer: 0.0, heading: [-176.50664769016274, -214.16807564409714]}
goal:  {x: -43.547734949298906, y: 1.7859567768077618, steer: 0.0, heading: [-174.4286465482253, -180.888085389573]}
limits: {steer: 31.43062728674859, jackknife: [46.269627999599436]}
room: {polygon: [[-24.378964040214736, 4.628761991875058], [-54.457713435769456, 2.7925697575033817], [-53.92547882875838, -5.925989805191781], [-23.846729433203656, -4.089797570820105]]}
planner: {clearance_margin: 0.05}
