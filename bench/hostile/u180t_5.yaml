# car + 2.5 m trailer turning 180 deg by forward-reverse-forward in a box 15.0 x 10.7 m slid round the witness; steer 34.8, jackknife 66.3; witness 2 cusp(s), length 20.75 m, min clearance 0.1388 m (margin 0.050), rot 20.6 deg, offset (26, 23), unit meter
name: u180t_5
units: {length: meter, angle: degree}
vehicle:
  wheelbase: 2.7279465161007077
  length: 4.627946516100708
  width: 1.85
  rear_overhang: 1.0
  trailers:
    - {hitch_offset: 1.0578840879999067, hitch_to_axle: 1.908785963761745, length: 2.5450479516823266, width: 1.8403338329092098}
start: {x: 25.510455930982815, y: 22.59649017020456, steer: 0.0, heading: [20.60908348974367, 20.60908348974367]}
goal:  {x: 21.111904927883668, y: 28.47403739574204, steer: 0.0, heading: [200.66558150553092, 196.82789335105585]}
limits: {steer: 34.83865796038192, jackknife: [66.26996256264323]}
room: {polygon: [[20.521989285587217, 19.338975731521813], [34.587354604119625, 24.62834405571936], [30.83842145696878, 34.59741995240155], [16.773056138436374, 29.308051628204005]]}
planner: {clearance_margin: 0.05}
