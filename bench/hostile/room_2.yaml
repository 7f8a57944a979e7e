# hostile24 c5: car + 4.3 m trailer forward U-turn in a pentagon room (scale 11.19 m, area 297.9 m2) just large enough for the witness (min scale x 1.006); rot -27.3 deg, offset (-44, 15); witness 0 direction change(s)
name: room_2
units: {length: meter, angle: degree}
vehicle:
  wheelbase: 3.1314563326576277
  length: 5.025779073468559
  width: 1.9
  rear_overhang: 0.994322740810931
  trailers:
    - {hitch_offset: 1.1443227408109309, hitch_to_axle: 2.9956894311348745, length: 4.279556330192678, width: 1.9}
start: {x: -39.46118357802547, y: 26.38390165575028, steer: 0.0, heading: [152.57283254309178, 128.72006870684905]}
goal:  {x: -44.113471492114144, y: 14.910707785656925, steer: 0.0, heading: [-27.28353341079709, -27.28353341079709]}
limits:
  steer: 35.724151465816085
  jackknife: [69.2161181993468]
room: {polygon: [[-47.90186023356265, 10.505490913510593], [-34.74415151514181, 10.502710052945128], [-30.675551158552665, 23.015575335939104], [-41.31872656996147, 30.751732238043424], [-51.9651710790284, 23.020074862852006]]}
planner:
  clearance_margin: 0.06070530821683057
