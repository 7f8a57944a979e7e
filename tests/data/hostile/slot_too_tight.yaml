# The paper's parallel park with the slot 1.5 in longer than the car at each
# end (0.5 in beyond the margin): no primitive of any level fits in the slot,
# turning the wheels at standstill or not, so every search from the goal
# exhausts its space at once (the order of the levels after that is tested;
# the scenario need not be feasible).
name: slot_too_tight
units: {length: inch, angle: degree}
vehicle: {wheelbase: 26.5, length: 48, width: 18.5, rear_overhang: 9.0, trailers: []}
start: {x: -10, y: -15, steer: 0, heading: [0]}
goal: {x: -10, y: -48, steer: 0, heading: [0]}
limits: {steer: 12}
room: {box: {x: [-150, 150], y: [-100, 40]}}
obstacles:
  - {name: rear_box, box: {x: [-44.5, -20.5], y: [-57.25, -38.75]}}
  - {name: front_box, box: {x: [30.5, 54.5], y: [-57.25, -38.75]}}
planner: {clearance_margin: 1.0}
