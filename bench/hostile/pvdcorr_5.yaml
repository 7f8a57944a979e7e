# pv double trailer reversing straight (entry offset 4.7 in) into a dead-end corridor 27.2 in wide (widest body 22.5), 182 in long; steer 13.1, jackknife 45.1; witness 0 cusp(s), length 8.10 m, min clearance 0.0592 m (margin 0.025), rot 0.0 deg, offset (0, 0), unit inch
name: pvdcorr_5
units: {length: inch, angle: degree}
vehicle:
  wheelbase: 26.499999999999996
  length: 47.99999999999999
  width: 18.5
  rear_overhang: 9.0
  trailers:
    - {hitch_offset: 9.0, hitch_to_axle: 33.0, length: 39.0, width: 22.5}
    - {hitch_offset: 5.312620609751723, hitch_to_axle: 33.0, length: 39.0, width: 22.5}
start: {x: 318.71956435173996, y: 4.705557438219704, steer: 0.0, heading: [3.975693351829396e-16, 0.8887762281082483, 2.0692733432383648]}
goal:  {x: 0.0, y: 0.0, steer: 0.0, heading: [0.0, 0.0, 0.0]}
limits: {steer: 13.085390426998277, jackknife: [45.11910230171129, 45.11910230171129]}
room: {polygon: [[-89.80364894410202, -42.29097801567777], [367.9045415282438, -42.29097801567777], [367.9045415282438, 45.45214569229538], [-89.80364894410202, 45.45214569229538]]}
obstacles:
  - {name: wall_r, polygon: [[-89.80364894410202, -42.29097801567777], [95.56387091972236, -42.29097801567777], [95.56387091972236, -13.580988506349591], [-89.80364894410202, -13.580988506349591]]}
  - {name: wall_l, polygon: [[-89.80364894410202, 13.580988506349591], [95.56387091972236, 13.580988506349591], [95.56387091972236, 45.45214569229538], [-89.80364894410202, 45.45214569229538]]}
planner: {clearance_margin: 1.0}
