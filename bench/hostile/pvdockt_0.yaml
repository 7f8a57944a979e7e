# pv tight dock (room and dock just large enough for one arc): CATmobile + trailer (len 37.6 in, M 7.0, L 28.1, w 25.3) backs into a 30.3 in dock; steer 13.5, jackknife 65.7, triangle obstacle; witness 0 cusp(s), length 8.08 m, min clearance 0.0456 m (margin 0.025), rot 0.0 deg, offset (0, 0), unit inch
name: pvdockt_0
units: {length: inch, angle: degree}
vehicle:
  wheelbase: 26.499999999999996
  length: 47.99999999999999
  width: 18.5
  rear_overhang: 9.0
  trailers:
    - {hitch_offset: 6.996220345884812, hitch_to_axle: 28.070239912056767, length: 37.620413799915426, width: 25.310667478181703}
start: {x: -183.22712618811246, y: 167.6143534338275, steer: 0.0, heading: [180.00000000000085, 179.02077200649342]}
goal:  {x: 21.11780527157673, y: 0.0, steer: 0.0, heading: [90.0, 90.0]}
limits: {steer: 13.467634151715592, jackknife: [65.70397971945802]}
room: {polygon: [[-224.6534911618645, -46.41323880916962], [36.4279733940767, -46.41323880916962], [36.4279733940767, 184.84361406521572], [-224.6534911618645, 184.84361406521572]]}
obstacles:
  - {name: left_dock, polygon: [[-224.6534911618645, -46.41323880916962], [5.991971032793408, -46.41323880916962], [5.991971032793408, -18.07542782957736], [-224.6534911618645, -18.07542782957736]]}
  - {name: right_dock, polygon: [[36.24363951036006, -46.41323880916962], [36.4279733940767, -46.41323880916962], [36.4279733940767, -18.07542782957736], [36.24363951036006, -18.07542782957736]]}
  - {name: triangle, polygon: [[-16.395814850088374, 0.0], [-1.612552258185003, 0.0], [-13.820683593608216, -16.294441576669215]]}
planner: {clearance_margin: 1.0}
