# hostile24 c5: tug + 2 carts forward loop of more than 200 deg in a scalene_triangle room (scale 9.21 m, area 147.4 m2) just large enough for the witness (min scale x 1.027); rot 0.0 deg, offset (-17, 15); witness 0 direction change(s)
name: room_9
units: {length: meter, angle: degree}
vehicle:
  wheelbase: 1.2
  length: 2.1
  width: 1.0
  rear_overhang: 0.4
  trailers:
    - {hitch_offset: 0.6, hitch_to_axle: 1.8, length: 2.4, width: 1.1}
    - {hitch_offset: 0.7, hitch_to_axle: 1.8, length: 2.4, width: 1.1}
start: {x: -20.464066667036548, y: 18.409964720791283, steer: 0.0, heading: [220.2700643661518, 203.81705631254763, 150.49701032942926]}
goal:  {x: -17.229927694659395, y: 15.043900093039667, steer: 0.0, heading: [0.0, 0.0, 0.0]}
limits:
  steer: 40.0
  jackknife: [70.0, 70.0]
room: {polygon: [[-9.95810803640924, 20.889143259912302], [-29.949319593956783, 24.614991194408542], [-19.497285542295877, 7.915784306979563]]}
planner:
  clearance_margin: 0.047719821926356286
