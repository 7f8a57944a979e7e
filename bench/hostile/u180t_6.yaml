# car + 2.5 m trailer turning 180 deg by forward-reverse-forward in a box 13.5 x 11.1 m slid round the witness; steer 32.0, jackknife 76.5; witness 2 cusp(s), length 19.76 m, min clearance 0.1086 m (margin 0.050), rot -143.4 deg, offset (34, 11), unit meter
name: u180t_6
units: {length: meter, angle: degree}
vehicle:
  wheelbase: 2.8470784497776616
  length: 4.7470784497776615
  width: 1.85
  rear_overhang: 1.0
  trailers:
    - {hitch_offset: 0.9471035473911654, hitch_to_axle: 1.8724440866885628, length: 2.4965921155847504, width: 1.7142644314493536}
start: {x: 34.14281889281749, y: 11.424175694561725, steer: 0.0, heading: [-143.36952160283678, -143.36952160283678]}
goal:  {x: 39.94515599469712, y: 6.225463216744406, steer: 0.0, heading: [36.7511585421771, 29.001125318263423]}
limits: {steer: 31.99090403100358, jackknife: [76.5035492378882]}
room: {polygon: [[37.757955696143725, 15.632661919905305], [26.88515570600841, 7.548830661826394], [33.51218082363969, -1.3645566087945005], [44.384980813775, 6.71927464928441]]}
planner: {clearance_margin: 0.05}
