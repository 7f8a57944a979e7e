# car + 2.9 m trailer (train 7.8 m) turning round (K-turn) in a street 11.67 m wide = 1.50 x train; steer 37.6, jackknife 72.1; witness 4 cusp(s), length 36.05 m, min clearance 0.0423 m (margin 0.030), rot 0.0 deg, offset (-18, 2), unit meter
name: tkturn_3
units: {length: meter, angle: degree}
vehicle:
  wheelbase: 2.8245035644269056
  length: 4.881544266187877
  width: 1.777796661179572
  rear_overhang: 0.9331881286300117
  trailers:
    - {hitch_offset: 0.9789327754210548, hitch_to_axle: 2.025713446171236, length: 2.852702262365132, width: 1.7650425035984425}
start: {x: -17.98380283705444, y: 0.7283363049311459, steer: 0.0, heading: [0.0, 0.0]}
goal:  {x: -32.4201764447051, y: 4.775976819931284, steer: 0.0, heading: [180.0254435229551, 175.904415845461]}
limits: {steer: 37.64165428637956, jackknife: [72.09368063058255]}
room: {polygon: [[-38.99894633779502, -4.247790046382872], [-8.878136750546101, -4.247790046382872], [-8.878136750546101, 7.422196716633207], [-38.99894633779502, 7.422196716633207]]}
planner: {clearance_margin: 0.03}
