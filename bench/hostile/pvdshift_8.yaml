# pv double trailer lateral shift 18.5 in driving forward (start and goal aligned to <0.1 deg), room 719.9 x 51.4 in; steer 17.3, jackknife 51.3; witness 0 cusp(s), length 14.83 m, min clearance 0.0557 m (margin 0.025), rot 0.0 deg, offset (0, 0), unit inch
name: pvdshift_8
units: {length: inch, angle: degree}
vehicle:
  wheelbase: 26.499999999999996
  length: 47.99999999999999
  width: 18.5
  rear_overhang: 9.0
  trailers:
    - {hitch_offset: 9.0, hitch_to_axle: 28.649159103103678, length: 37.76221448282048, width: 22.5}
    - {hitch_offset: 8.963718711556506, hitch_to_axle: 38.8974478791508, length: 44.30168119072778, width: 22.5}
start: {x: 0.0, y: 0.0, steer: 0.0, heading: [0.0, 0.0, 0.0]}
goal:  {x: 581.4403191031394, y: 18.500834115551395, steer: 0.0, heading: [-1.1927080055488188e-15, 1.016926543213046e-06, 0.0003290725549572197]}
limits: {steer: 17.33096513950879, jackknife: [51.3451338591038, 51.3451338591038]}
room: {polygon: [[-95.28822796258119, -13.782967684557054], [624.6584724432283, -13.782967684557054], [624.6584724432283, 37.66259214336854], [-95.28822796258119, 37.66259214336854]]}
planner: {clearance_margin: 1.0}
