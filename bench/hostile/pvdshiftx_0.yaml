# pv double trailer shifted 16.2 in sideways at the same x (-0.6 in off), ends aligned within 0.80 deg, room 344.7 x 52.1 in; steer 19.4, jackknife 52.9; witness 1 cusp(s), length 10.79 m, min clearance 0.0625 m (margin 0.025), rot 0.0 deg, offset (0, 0), unit inch
name: pvdshiftx_0
units: {length: inch, angle: degree}
vehicle:
  wheelbase: 26.499999999999996
  length: 47.99999999999999
  width: 18.5
  rear_overhang: 9.0
  trailers:
    - {hitch_offset: 9.0, hitch_to_axle: 27.367238450573012, length: 37.53313484254734, width: 22.5}
    - {hitch_offset: 9.613567751335758, hitch_to_axle: 31.38547276919301, length: 42.31833323764921, width: 22.5}
start: {x: 0.5591155771548023, y: 16.240606827613515, steer: 0.0, heading: [2.4848083448933726e-15, 0.0810528080007417, 0.8012966580961973]}
goal:  {x: 0.0, y: 0.0, steer: 0.0, heading: [0.0, 0.0, 0.0]}
limits: {steer: 19.410859398082916, jackknife: [52.94757508461024, 52.94757508461024]}
room: {polygon: [[-302.6390585902284, -15.19823667168348], [42.01817620379207, -15.19823667168348], [42.01817620379207, 36.859220499304065], [-302.6390585902284, 36.859220499304065]]}
planner: {clearance_margin: 1.0}
