# car + 2.2 m trailer (train 6.8 m) turning round (K-turn) in a street 11.62 m wide = 1.70 x train; steer 32.2, jackknife 82.4; witness 8 cusp(s), length 61.61 m, min clearance 0.0632 m (margin 0.050), rot 106.3 deg, offset (4, -48), unit meter
name: tkturn_9
units: {length: meter, angle: degree}
vehicle:
  wheelbase: 2.7894039412641862
  length: 4.762379130287703
  width: 1.8074136807458014
  rear_overhang: 1.0768286924904922
  trailers:
    - {hitch_offset: 0.9469101605423188, hitch_to_axle: 1.5535598636798826, length: 2.2004215506159457, width: 1.7697424763780218}
start: {x: 5.440455382443437, y: -47.12832779924407, steer: 0.0, heading: [106.33987751624402, 106.33987751624402]}
goal:  {x: 4.513564399381219, y: -61.66293669688655, steer: 0.0, heading: [286.4390681553686, 284.82157034522544]}
limits: {steer: 32.20100559196891, jackknife: [82.38240050829793]}
room: {polygon: [[14.794190061365903, -64.02151547723437], [6.917707809315387, -37.155473028436134], [-4.229022371816014, -40.423428202980446], [3.647459880234501, -67.28947065177869]]}
planner: {clearance_margin: 0.05}
