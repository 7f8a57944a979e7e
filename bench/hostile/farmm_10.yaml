# copy of jkstart_0 in millimetres moved by (1000012346, -999993211) mm; original: train starting jackknifed at 91% of its 54 deg limit (2 trailer(s)), unfolds forward in a box slid round the witness and backs 4.0 m; steer 28.7; witness 1 cusp(s), length 27.00 m, min clearance 0.1
name: farmm_10
units: {length: millimeter, angle: degree}
vehicle:
  wheelbase: 2823.100868113942
  length: 4723.100868113942
  width: 1850.0
  rear_overhang: 1000.0
  trailers:
  - {hitch_offset: 1200.0, hitch_to_axle: 2817.224064188503, length: 3756.2987522513367, width: 1973.4416685003218}
  - {hitch_offset: 412.69573547626015, hitch_to_axle: 2292.6678543534395, length: 3056.8904724712525, width: 1616.0035322077038}
start:
  x: 1000054473.7405912
  y: -1000007763.8013948
  steer: 0.0
  heading: [49.93195580792208, 98.47233126815392, 139.72625565804722]
goal:
  x: 1000065380.804427
  y: -999992213.3208376
  steer: 0.0
  heading: [50.833491704588006, 51.241652296419765, 52.42592035901242]
limits:
  steer: 28.683847325320986
  jackknife: [53.52510612469658, 48.394301526476056]
room:
  polygon:
  - [1000055941.6226414, -1000014934.2960787]
  - [1000076141.7283776, -999990918.726808]
  - [1000069441.1339841, -999985282.6865493]
  - [1000049241.028248, -1000009298.2558199]
planner: {clearance_margin: 50.0}
