# hostile24 c7: B-double: truck + 2 semitrailers on fifth wheels (hitch offsets -0.5 and -0.3) (train 23.3 m) reversing round an L-corner into a dead-end corridor turning right, corridor/bay 4.13 m wide (1.65 widest body), aisle to far wall 10.95 m; rot 115.7 deg, offset (-47, 42); witness 0 direction change(s)
name: misc_8
units: {length: meter, angle: degree}
vehicle:
  wheelbase: 3.6
  length: 6.0
  width: 2.5
  rear_overhang: 1.2
  trailers:
    - {hitch_offset: -0.5, hitch_to_axle: 6.0, length: 8.0, width: 2.5}
    - {hitch_offset: -0.3, hitch_to_axle: 6.5, length: 8.5, width: 2.5}
start: {x: -40.24761174045624, y: 8.098762236242662, steer: 0.0, heading: [295.67990775551607, 295.12534238280296, 291.726529408743]}
goal:  {x: -42.36536519430068, y: 44.12013004647848, steer: 0.0, heading: [205.71031273047487, 205.71031273047487, 205.71031273047487]}
limits:
  steer: 38.0
  jackknife: [75.0, 75.0]
room: {polygon: [[-12.469258361367473, 14.263919543887011], [-30.40716719758354, 51.51897923056228], [-57.70508751636575, 38.37532544997952], [-39.767178680149684, 1.1202657633042552]]}
obstacles:
  - {name: inner_corner, polygon: [[-10.812767887254086, 14.778882443805818], [-27.070055300652882, 48.5434766593136], [-44.78334644486781, 40.014718299870566], [-28.526059031469014, 6.2501240843627865]]}
planner:
  clearance_margin: 0.1
