# A car parked in a perpendicular garage 1.96 m wide with its wheels at full
# lock (35 degrees) and 3 cm of play beyond the margin (a hostile tester's
# scenario, session 17): every move from the start collides until the
# wheels are turned back at standstill.
name: unpark_full_lock
units: {length: m, angle: degree}
vehicle:
  wheelbase: 2.7
  length: 4.7
  width: 1.85
  rear_overhang: 1
  trailers: []
start: {x: -6, y: -3.7500, steer: 35, heading: [90]}
goal: {x: 8, y: 4, steer: 0, heading: [0]}
limits: {steer: 35}
room: {box: {x: [-15, 15], y: [-4.8070, 8]}}
obstacles:
  - {name: left, box: {x: [-15, -6.9820], y: [-4.8070, 0]}}
  - {name: mid, box: {x: [-5.0180, 15.0000], y: [-4.8070, 0]}}
