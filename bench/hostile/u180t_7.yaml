# car + 2.9 m trailer turning 180 deg by forward-reverse-forward in a box 14.2 x 9.6 m slid round the witness; steer 37.6, jackknife 73.9; witness 2 cusp(s), length 17.10 m, min clearance 0.1599 m (margin 0.050), rot 22.2 deg, offset (-30, -22), unit meter
name: u180t_7
units: {length: meter, angle: degree}
vehicle:
  wheelbase: 2.602887460379549
  length: 4.502887460379549
  width: 1.85
  rear_overhang: 1.0
  trailers:
    - {hitch_offset: 1.2237342914544764, hitch_to_axle: 2.1573080598315943, length: 2.876410746442126, width: 1.6957894079226963}
start: {x: -30.179147495495183, y: -22.31086011309591, steer: 0.0, heading: [22.232356486700684, 22.232356486700684]}
goal:  {x: -35.73966713418845, y: -18.10715951697744, steer: 0.0, heading: [202.2904314383435, 194.85837020799218]}
limits: {steer: 37.62691887237946, jackknife: [73.93852340006634]}
room: {polygon: [[-36.44018621089663, -26.181133733226126], [-23.25671539758066, -20.79237198603472], [-26.880609847985266, -11.9266048657223], [-40.06408066130123, -17.315366612913706]]}
planner: {clearance_margin: 0.05}
