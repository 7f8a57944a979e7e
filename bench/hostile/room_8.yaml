# hostile24 c5: car + 4.0 m trailer forward U-turn in a trapezoid room (scale 13.96 m, area 362.4 m2) just large enough for the witness (min scale x 1.026); rot -63.3 deg, offset (34, -9); witness 0 direction change(s)
name: room_8
units: {length: meter, angle: degree}
vehicle:
  wheelbase: 3.1623195811292812
  length: 5.016995154447963
  width: 1.9
  rear_overhang: 0.9546755733186817
  trailers:
    - {hitch_offset: 1.1046755733186817, hitch_to_axle: 2.8287986729181434, length: 4.041140961311633, width: 1.9}
start: {x: 46.853201485407354, y: 0.27845577117635134, steer: 0.0, heading: [116.60383549917782, 104.62079547925919]}
goal:  {x: 34.12832978371513, y: -8.57874147385045, steer: 0.0, heading: [-63.31754387409773, -63.31754387409773]}
limits:
  steer: 34.07759977496649
  jackknife: [62.60566117021987]
room: {polygon: [[50.804344757107884, 7.20776648976792], [25.94469884571906, -5.496574377445041], [39.16072369610932, -17.55388522915542], [52.833528947373175, -10.566497752188294]]}
planner:
  clearance_margin: 0.062184014412227775
