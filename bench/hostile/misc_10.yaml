# hostile24 c7: car starting with the wheels at +31.95 deg and ending at -31.95 deg (limit 33); rot -120.9 deg, offset (33, 7); witness 2 direction change(s)
name: misc_10
units: {length: meter, angle: degree}
vehicle:
  wheelbase: 2.7
  length: 4.6
  width: 1.85
  rear_overhang: 0.9
  trailers: []
start: {x: 32.94536692014256, y: 7.453165663800753, steer: 31.949999999999996, heading: [-120.93640036114799]}
goal:  {x: 31.484988052866797, y: 4.285983817796625, steer: -31.949999999999996, heading: [-127.73621879028155]}
limits:
  steer: 33.0
room: {polygon: [[34.65527583645708, 18.086895559651413], [23.345377625904906, -0.7833509269991721], [35.353716299228005, -7.980558879168736], [46.66361450978018, 10.88968760748185]]}
obstacles:
  - {name: kerb, polygon: [[35.08414507479005, 17.8298524185025], [23.774246864237874, -1.040394068148085], [24.031568407237653, -1.1946199528374328], [35.341466617789834, 17.675626533813155]]}
planner:
  clearance_margin: 0.05
