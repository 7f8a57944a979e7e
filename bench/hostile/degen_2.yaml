# hostile24 c6: car+trailer goal 1.2 cm from the start after a forward arc and a straight reverse (headings differ by 0.01/-0.01 deg), in a box just around the vehicle (+86 cm each side); rot -36.6 deg, offset (-2, -7); witness 2 direction change(s)
name: degen_2
units: {length: meter, angle: degree}
vehicle:
  wheelbase: 2.9482937662828763
  length: 4.848293766282876
  width: 1.9
  rear_overhang: 1.0
  trailers:
    - {hitch_offset: 1.15, hitch_to_axle: 2.709263665846781, length: 3.8703766654954013, width: 1.9}
start: {x: -1.7597911992131685, y: -6.821329936510246, steer: 0.0, heading: [-36.58296163085171, -36.58296163085171]}
goal:  {x: -1.7497753921963468, y: -6.828801240174511, steer: 0.0, heading: [-36.570989105776796, -36.58899001276932]}
limits:
  steer: 37.74962940720014
  jackknife: [59.57851634382068]
room: {polygon: [[-7.919732412295962, -4.612789434887439], [1.5615059519817693, -11.649804840276497], [3.836777882523754, -8.584244474940583], [-5.644460481753977, -1.547229069551527]]}
planner:
  clearance_margin: 0.0577769215539843
