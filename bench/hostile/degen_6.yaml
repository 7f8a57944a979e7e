# hostile24 c6: goal = start position, heading +13.3 deg, in a box just large enough for a 6-move witness; rot 0.0 deg, offset (-15, -38); witness 5 direction change(s)
name: degen_6
units: {length: meter, angle: degree}
vehicle:
  wheelbase: 2.8671595862648136
  length: 4.754543335381778
  width: 1.8244005267511558
  rear_overhang: 0.9400968085117133
  trailers: []
start: {x: -15.400412561635868, y: -37.8105403852426, steer: 0.0, heading: [0.0]}
goal:  {x: -15.400412561635868, y: -37.8105403852426, steer: 0.0, heading: [13.337537396796765]}
limits:
  steer: 36.413449855222574
room: {polygon: [[-16.725496416503972, -38.9915332894143], [-11.231869730740229, -38.9915332894143], [-11.231869730740229, -35.96647160001093], [-16.725496416503972, -35.96647160001093]]}
planner:
  clearance_margin: 0.0460252735640095
