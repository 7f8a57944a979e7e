# copy of u180t_2 in millimetres moved by (1000012346, -999993211) mm; original: car + 2.5 m trailer turning 180 deg by forward-reverse-forward in a box 15.0 x 11.2 m slid round the witness; steer 33.7, jackknife 72.3; witness 2 cusp(s), length 20.99 m, min clearance 0.1440 m (m
name: farmm_4
units: {length: millimeter, angle: degree}
vehicle:
  wheelbase: 2928.9544693514563
  length: 4828.954469351457
  width: 1850.0
  rear_overhang: 1000.0
  trailers:
  - {hitch_offset: 1078.6634341823872, hitch_to_axle: 1864.6269326532652, length: 2486.1692435376867, width: 1799.5515547583034}
start:
  x: 999978437.9574447
  y: -1000015216.625749
  steer: 0.0
  heading: [15.826638573636341, 15.826638573636341]
goal:
  x: 999974364.7465975
  y: -1000008433.1217293
  steer: 0.0
  heading: [195.84577489501615, 191.94283083806047]
limits:
  steer: 33.65182735914814
  jackknife: [72.25908332921226]
room:
  polygon:
  - [999972896.3377081, -1000018094.5714964]
  - [999987287.9337711, -1000014014.9324757]
  - [999984242.3456997, -1000003271.1208112]
  - [999969850.7496368, -1000007350.7598319]
planner: {clearance_margin: 50.0}
