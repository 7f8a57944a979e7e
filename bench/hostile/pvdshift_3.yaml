# pv double trailer lateral shift 20.7 in driving reverse (start and goal aligned to <0.1 deg), room 788.1 x 52.4 in; steer 18.0, jackknife 50.0; witness 0 cusp(s), length 16.69 m, min clearance 0.0686 m (margin 0.025), rot 0.0 deg, offset (0, 0), unit inch
name: pvdshift_3
units: {length: inch, angle: degree}
vehicle:
  wheelbase: 26.499999999999996
  length: 47.99999999999999
  width: 18.5
  rear_overhang: 9.0
  trailers:
    - {hitch_offset: 9.0, hitch_to_axle: 33.0, length: 39.0, width: 22.5}
    - {hitch_offset: 5.46840614975167, hitch_to_axle: 33.0, length: 39.0, width: 22.5}
start: {x: 654.5272721084785, y: 20.722051557643972, steer: 0.0, heading: [-2.4848083448933725e-16, 1.1495890924105257e-06, 2.2710113856216336e-05]}
goal:  {x: 0.0, y: 0.0, steer: 0.0, heading: [0.0, 0.0, 0.0]}
limits: {steer: 17.970541824138046, jackknife: [49.97844965948971, 49.97844965948971]}
room: {polygon: [[-90.55035481742432, -14.23939628154306], [697.5672535854175, -14.23939628154306], [697.5672535854175, 38.205072171706355], [-90.55035481742432, 38.205072171706355]]}
planner: {clearance_margin: 1.0}
