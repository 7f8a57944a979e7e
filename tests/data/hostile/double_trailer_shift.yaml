# The paper's double-trailer experiment varied (session 18's variants of the
# paper's experiments): the CATmobile 0.4 % larger, trailers 34.2 in from
# hitch to axle, shifted 6.2 in sideways and 16.7 in back in the same
# corridor, with other limits and no planner settings but the margin. The
# shift is below the front end's goal region (0.2 wheelbases here), and no
# search finds a path in its budget; a named guess converges.
name: double_trailer_shift
units: {length: inch, angle: degree}
vehicle:
  wheelbase: 26.611
  length: 48.201
  width: 18.578
  rear_overhang: 9.038
  trailers:
    - {hitch_offset: 9.038, hitch_to_axle: 34.248, length: 39, width: 22.5}
    - {hitch_offset: 6.0, hitch_to_axle: 34.248, length: 39, width: 22.5}
start: {x: 0, y: 0, steer: 0, heading: [0, 0, 0]}
goal: {x: -16.743, y: -6.213, steer: 0, heading: [0, 0, 0]}
limits: {steer: 11.30, jackknife: [57.1, 57.1]}
room: {box: {x: [-130, 125], y: [-32, 18]}}
planner: {clearance_margin: 1.0}
