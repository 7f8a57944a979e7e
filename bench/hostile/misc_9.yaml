# hostile24 c7: car: goal 360 deg from the start heading (a full loop round a pillar), 3.5 m from the start; rot -134.9 deg, offset (-10, -39); witness 0 direction change(s)
name: misc_9
units: {length: meter, angle: degree}
vehicle:
  wheelbase: 2.7
  length: 4.6
  width: 1.85
  rear_overhang: 0.9
  trailers: []
start: {x: -9.927044320194398, y: -38.55554067061986, steer: 0.0, heading: [-134.9144085733973]}
goal:  {x: -12.404802564632769, y: -41.04013015181714, steer: 0.0, heading: [224.9929608431]}
limits:
  steer: 34.0
room: {polygon: [[-7.11129610298104, -30.06604351370534], [-22.6443890534564, -45.6456142199826], [-8.430409682075826, -59.81718973604192], [7.102683268399535, -44.23761902976466]]}
obstacles:
  - {name: pillar, polygon: [[-8.82471341558328, -45.29046501912221], [-6.4175166007011075, -45.93161882375952], [-4.658662710711061, -44.16750213248123], [-5.307005635603188, -41.76223163656563], [-7.714202450485359, -41.12107783192832], [-9.473056340475408, -42.88519452320661]]}
planner:
  clearance_margin: 0.06
