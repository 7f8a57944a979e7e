# hostile24 c5: car + 3.2 m trailer forward U-turn in a triangle room (scale 20.85 m, area 564.6 m2) just large enough for the witness (min scale x 1.027); rot -95.7 deg, offset (1000020, 1000069); witness 0 direction change(s)
name: room_11
units: {length: meter, angle: degree}
vehicle:
  wheelbase: 3.0453370489171974
  length: 5.008071515202705
  width: 1.9
  rear_overhang: 1.062734466285507
  trailers:
    - {hitch_offset: 1.2127344662855069, hitch_to_axle: 2.251949716908308, length: 3.217071024154726, width: 1.9}
start: {x: 1000034.0498069901, y: 1000071.8352104035, steer: 0.0, heading: [84.19484152532578, 79.84124413336122]}
goal:  {x: 1000019.76983397, y: 1000069.3858825116, steer: 0.0, heading: [-95.70910176102484, -95.70910176102484]}
limits:
  steer: 37.03456966804926
  jackknife: [65.99323657772888]
room: {polygon: [[1000014.4797828465, 1000053.7596033223], [1000048.905367858, 1000064.6593116007], [1000022.2531510893, 1000089.0228886218]]}
planner:
  clearance_margin: 0.05501402684923554
