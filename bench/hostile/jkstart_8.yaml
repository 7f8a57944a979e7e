# train starting jackknifed at 86% of its 36 deg limit (1 trailer(s)), unfolds forward in a box slid round the witness and backs 4.4 m; steer 31.5; witness 1 cusp(s), length 30.65 m, min clearance 0.0923 m (margin 0.050), rot 114.2 deg, offset (5, -12), unit meter
name: jkstart_8
units: {length: meter, angle: degree}
vehicle:
  wheelbase: 2.9383498762148834
  length: 4.838349876214883
  width: 1.85
  rear_overhang: 1.0
  trailers:
    - {hitch_offset: 1.2, hitch_to_axle: 2.564069317967009, length: 3.418759090622679, width: 1.6172977435030076}
start: {x: 5.392483721242911, y: -12.483929358583445, steer: 0.0, heading: [114.2138444701956, 83.41666340010131]}
goal:  {x: 1.1554582546890915, y: 8.884900162933663, steer: 0.0, heading: [104.52618658495089, 104.20700386300328]}
limits: {steer: 31.48853559195056, jackknife: [35.97856453113233]}
room: {polygon: [[13.986411914998403, -13.722257555678876], [-0.0795834794356578, 17.555786039801042], [-9.078778316844527, 13.508773548428316], [4.987217077589532, -17.769270047051602]]}
planner: {clearance_margin: 0.05}
