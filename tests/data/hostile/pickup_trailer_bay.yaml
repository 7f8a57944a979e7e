# A pickup (wheelbase 3.5 m) backing a 6 m trailer into a bay 3.6 m wide between
# parked trucks with trailers, from a lane 8 m wide (a hostile tester's scenario,
# session 17). Searched from the bay with one cell size everywhere, the
# train pulled out of the bay cannot change lock between its short moves.
name: pickup_trailer_bay
units: {length: m, angle: degree}
vehicle:
  wheelbase: 3.5
  length: 5.9
  width: 2
  rear_overhang: 1.2
  trailers:
    - {hitch_offset: 1.5, hitch_to_axle: 4.5, length: 6, width: 2.4}
start: {x: -18, y: 16.5, steer: 0, heading: [0, 0]}
goal: {x: 0, y: 7.8, steer: 0, heading: [90, 90]}
limits: {steer: 32, jackknife: [70]}
room: {box: {x: [-40, 40], y: [0, 20.5]}}
obstacles:
  - {name: trailer_L1, box: {x: [-4.2, -1.8], y: [0.3, 6.3]}}
  - {name: truck_L1, box: {x: [-4, -2], y: [6.6, 12.5]}}
  - {name: trailer_R1, box: {x: [1.8, 4.2], y: [0.3, 6.3]}}
  - {name: truck_R1, box: {x: [2, 4], y: [6.6, 12.5]}}
  - {name: trailer_L2, box: {x: [-7.2, -4.8], y: [0.3, 6.3]}}
  - {name: truck_L2, box: {x: [-7, -5], y: [6.6, 12.5]}}
  - {name: trailer_R2, box: {x: [4.8, 7.2], y: [0.3, 6.3]}}
  - {name: truck_R2, box: {x: [5, 7], y: [6.6, 12.5]}}
  - {name: trailer_L3, box: {x: [-10.2, -7.8], y: [0.3, 6.3]}}
  - {name: truck_L3, box: {x: [-10, -8], y: [6.6, 12.5]}}
  - {name: trailer_R3, box: {x: [7.8, 10.2], y: [0.3, 6.3]}}
  - {name: truck_R3, box: {x: [8, 10], y: [6.6, 12.5]}}
