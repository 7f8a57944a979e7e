# train starting jackknifed at 81% of its 44 deg limit (1 trailer(s)), unfolds forward in a box slid round the witness and backs 7.8 m; steer 28.9; witness 1 cusp(s), length 32.88 m, min clearance 0.0887 m (margin 0.050), rot -45.8 deg, offset (49, -17), unit centimeter
name: jkstart_7
units: {length: centimeter, angle: degree}
vehicle:
  wheelbase: 281.7943640643949
  length: 471.79436406439487
  width: 185.0
  rear_overhang: 100.0
  trailers:
    - {hitch_offset: 120.0, hitch_to_axle: 290.33235001989374, length: 387.10980002652497, width: 155.6276427002897}
start: {x: 4917.308579863988, y: -1690.8663063588172, steer: 0.0, heading: [-45.7958197463036, -81.51557557056968]}
goal:  {x: 5614.304267076989, y: -3253.225706925495, steer: 0.0, heading: [-61.924774006334204, -63.959744827772305]}
limits: {steer: 28.87267464190567, jackknife: [44.01637225659255]}
room: {polygon: [[3850.379443379189, -2040.2878776185826], [6120.059136424085, -4373.910048725509], [7067.181938291562, -3452.738911069266], [4797.502245246666, -1119.1167399623405]]}
planner: {clearance_margin: 5.0}
