# pv double trailer shifted 8.7 in sideways at the same x (-1.3 in off), ends aligned within 0.53 deg, room 314.9 x 43.6 in; steer 18.3, jackknife 63.5; witness 1 cusp(s), length 9.72 m, min clearance 0.0653 m (margin 0.025), rot 0.0 deg, offset (0, 0), unit inch
name: pvdshiftx_1
units: {length: inch, angle: degree}
vehicle:
  wheelbase: 26.499999999999996
  length: 47.99999999999999
  width: 18.5
  rear_overhang: 9.0
  trailers:
    - {hitch_offset: 9.0, hitch_to_axle: 31.466142889931316, length: 37.166461573091, width: 22.5}
    - {hitch_offset: 5.333109290008248, hitch_to_axle: 26.486030623782778, length: 32.664473058351206, width: 22.5}
start: {x: 0.0, y: 0.0, steer: 0.0, heading: [0.0, 0.0, 0.0]}
goal:  {x: -1.348888938658796, y: -8.706069295853894, steer: 0.0, heading: [1.5902773407317584e-15, -0.1224929978024082, -0.529921004151933]}
limits: {steer: 18.28543137272506, jackknife: [63.52850390315376, 63.52850390315376]}
room: {polygon: [[-272.5749761071396, -28.677504144608637], [42.31373474776182, -28.677504144608637], [42.31373474776182, 14.879206254777042], [-272.5749761071396, 14.879206254777042]]}
planner: {clearance_margin: 1.0}
