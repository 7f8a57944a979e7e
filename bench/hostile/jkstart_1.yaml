# train starting jackknifed at 92% of its 58 deg limit (1 trailer(s)), unfolds forward in a box slid round the witness and backs 4.4 m; steer 32.1; witness 1 cusp(s), length 28.06 m, min clearance 0.1416 m (margin 0.050), rot -80.8 deg, offset (-23, 14), unit millimeter
name: jkstart_1
units: {length: millimeter, angle: degree}
vehicle:
  wheelbase: 2759.6551945518354
  length: 4659.655194551835
  width: 1850.0
  rear_overhang: 1000.0
  trailers:
    - {hitch_offset: 1200.0, hitch_to_axle: 2726.6464128486846, length: 3635.5285504649128, width: 1781.3464046701774}
start: {x: -22546.480175869998, y: 13853.689950641332, steer: 0.0, heading: [-80.75421753208556, -134.02399229496277]}
goal:  {x: -27203.77094814888, y: -4494.249698762784, steer: 0.0, heading: [-91.81801586688563, -94.92364609108924]}
limits: {steer: 32.11166589110477, jackknife: [57.9177727646308]}
room: {polygon: [[-33275.342776794954, 16392.54148115539], [-28483.35831722483, -13045.004493846696], [-14833.092423654978, -10822.948956794336], [-19625.0768832251, 18614.597018207754]]}
planner: {clearance_margin: 50.0}
