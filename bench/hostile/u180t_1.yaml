# car + 3.4 m trailer turning 180 deg by forward-reverse-forward in a box 13.9 x 11.3 m slid round the witness; steer 32.8, jackknife 77.8; witness 2 cusp(s), length 20.71 m, min clearance 0.0878 m (margin 0.050), rot 175.7 deg, offset (-22, 31), unit meter
name: u180t_1
units: {length: meter, angle: degree}
vehicle:
  wheelbase: 2.9924904697718486
  length: 4.8924904697718485
  width: 1.85
  rear_overhang: 1.0
  trailers:
    - {hitch_offset: 1.1554799508976912, hitch_to_axle: 2.55784267283621, length: 3.4104568971149467, width: 1.8606403129558773}
start: {x: -22.223461834494596, y: 31.265346661136107, steer: 0.0, heading: [175.70208885565884, 175.70208885565884]}
goal:  {x: -21.93262116549993, y: 23.44131707862487, steer: 0.0, heading: [355.7560366288793, 339.843135222677]}
limits: {steer: 32.83576604841545, jackknife: [77.80442901526203]}
room: {polygon: [[-17.286060479100943, 32.14540142176546], [-31.13387623650788, 33.1861162105449], [-31.980581542497895, 21.919802706996258], [-18.132765785090957, 20.87908791821682]]}
planner: {clearance_margin: 0.05}
