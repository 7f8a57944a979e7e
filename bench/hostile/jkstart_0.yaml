# train starting jackknifed at 91% of its 54 deg limit (2 trailer(s)), unfolds forward in a box slid round the witness and backs 4.0 m; steer 28.7; witness 1 cusp(s), length 27.00 m, min clearance 0.1161 m (margin 0.050), rot 49.9 deg, offset (42, -15), unit meter
name: jkstart_0
units: {length: meter, angle: degree}
vehicle:
  wheelbase: 2.823100868113942
  length: 4.723100868113942
  width: 1.85
  rear_overhang: 1.0
  trailers:
    - {hitch_offset: 1.2, hitch_to_axle: 2.817224064188503, length: 3.756298752251337, width: 1.9734416685003218}
    - {hitch_offset: 0.41269573547626015, hitch_to_axle: 2.2926678543534393, length: 3.0568904724712525, width: 1.6160035322077038}
start: {x: 42.12806259117548, y: -14.55292439480683, steer: 0.0, heading: [49.93195580792208, 98.47233126815392, 139.72625565804722]}
goal:  {x: 53.03512642704797, y: 0.9975561624039415, steer: 0.0, heading: [50.833491704588006, 51.241652296419765, 52.42592035901242]}
limits: {steer: 28.683847325320986, jackknife: [53.52510612469658, 48.394301526476056]}
room: {polygon: [[43.595944641508396, -21.72341907865948], [63.79605037759582, 2.2921501919710714], [57.095455984064934, 7.928190450633019], [36.89535024797751, -16.087378819997532]]}
planner: {clearance_margin: 0.05}
