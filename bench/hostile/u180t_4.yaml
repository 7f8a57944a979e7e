# car + 2.0 m trailer turning 180 deg by forward-reverse-forward in a box 12.1 x 10.7 m slid round the witness; steer 35.1, jackknife 76.4; witness 2 cusp(s), length 16.54 m, min clearance 0.1601 m (margin 0.050), rot -94.1 deg, offset (18, 48), unit meter
name: u180t_4
units: {length: meter, angle: degree}
vehicle:
  wheelbase: 2.763105555437146
  length: 4.663105555437146
  width: 1.85
  rear_overhang: 1.0
  trailers:
    - {hitch_offset: 0.9827908969067457, hitch_to_axle: 1.5372925976768455, length: 2.0497234635691273, width: 1.5067051892854981}
start: {x: 18.17351870812061, y: 48.05896441376534, steer: 0.0, heading: [-94.09714472851269, -94.09714472851269]}
goal:  {x: 25.015059222830615, y: 48.5189968420684, steer: 0.0, heading: [86.0181301765686, 77.73856522595906]}
limits: {steer: 35.05643239280368, jackknife: [76.36850367725003]}
room: {polygon: [[17.241197108778096, 52.91070334535477], [16.375907080151286, 40.830843701884945], [27.00539471913745, 40.069444982455394], [27.87068474776426, 52.14930462592522]]}
planner: {clearance_margin: 0.05}
