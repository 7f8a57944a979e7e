# hostile24 c7: car + 3 on-axle trailers (hitch offsets 0) (train 13.6 m) reversing round an L-corner into a dead-end corridor turning right, corridor/bay 2.20 m wide (1.38 widest body), aisle to far wall 8.35 m; rot 0.0 deg, offset (27, 39); witness 0 direction change(s)
name: misc_6
units: {length: meter, angle: degree}
vehicle:
  wheelbase: 2.5
  length: 4.0
  width: 1.6
  rear_overhang: 0.8
  trailers:
    - {hitch_offset: 0.0, hitch_to_axle: 2.5, length: 3.2, width: 1.6}
    - {hitch_offset: 0.0, hitch_to_axle: 2.5, length: 3.2, width: 1.6}
    - {hitch_offset: 0.0, hitch_to_axle: 2.5, length: 3.2, width: 1.6}
start: {x: 2.993970296917883, y: 45.19631690571978, steer: 0.0, heading: [179.96764302621978, 179.947660248388, 179.78577786898964, 179.11997315078744]}
goal:  {x: 26.968091093750317, y: 34.997348720590885, steer: 0.0, heading: [90.0, 90.0, 90.0, 90.0]}
limits:
  steer: 35.0
  jackknife: [60.0, 60.0, 60.0]
room: {polygon: [[-0.8590981069203245, 26.49293216158214], [27.909337886144456, 26.49293216158214], [27.909337886144456, 46.86548858318418], [-0.8590981069203245, 46.86548858318418]]}
obstacles:
  - {name: inner_corner, polygon: [[-2.1664961776511227, 24.79734872059089], [25.708091093750316, 24.79734872059089], [25.708091093750316, 38.05050789865195], [-2.1664961776511227, 38.05050789865195]]}
planner:
  clearance_margin: 0.05
