# hostile24 c5: 3-point turn of 175 deg in a triangle room (scale 10.70 m, area 148.6 m2) just large enough for the witness (min scale x 1.011); rot 0.0 deg, offset (-46, 48); witness 2 direction change(s)
name: room_6
units: {length: meter, angle: degree}
vehicle:
  wheelbase: 2.8428736893504376
  length: 4.7263703695887305
  width: 1.834349016597102
  rear_overhang: 0.9493074656268167
  trailers: []
start: {x: -44.77589259591459, y: 49.148646528522455, steer: 0.0, heading: [174.25030141331337]}
goal:  {x: -46.00827516238789, y: 48.061053129207494, steer: 0.0, heading: [0.0]}
limits:
  steer: 34.396304681696535
room: {polygon: [[-33.204967463274826, 44.882731650084196], [-42.34488014075525, 60.998093691744266], [-51.73123672127612, 45.02501610384474]]}
planner:
  clearance_margin: 0.041764876068010166
