# train starting jackknifed at 88% of its 54 deg limit (2 trailer(s)), unfolds forward in a box slid round the witness and backs 5.9 m; steer 30.1; witness 1 cusp(s), length 26.94 m, min clearance 0.0840 m (margin 0.050), rot -109.7 deg, offset (-36, -33), unit meter
name: jkstart_2
units: {length: meter, angle: degree}
vehicle:
  wheelbase: 2.9625562838613515
  length: 4.862556283861352
  width: 1.85
  rear_overhang: 1.0
  trailers:
    - {hitch_offset: 1.2, hitch_to_axle: 2.491337859354043, length: 3.3217838124720576, width: 1.794554343592759}
    - {hitch_offset: 0.5751583376161917, hitch_to_axle: 2.04800019741133, length: 2.7306669298817736, width: 1.912816466180041}
start: {x: -35.7706882438511, y: -32.76679004956151, steer: 0.0, heading: [-109.65593593731663, -61.94455344513229, -29.095476092520308]}
goal:  {x: -36.514463931887086, y: -47.88494314191477, steer: 0.0, heading: [-97.34023183730775, -95.90082136548155, -92.8462577740351]}
limits: {steer: 30.148690001041604, jackknife: [54.39389780158318, 52.9926606537568]}
room: {polygon: [[-39.03101768940666, -26.426368286362944], [-48.84977399818951, -53.91568697938336], [-36.839773128005326, -58.20547215483587], [-27.02101681922247, -30.716153461815452]]}
planner: {clearance_margin: 0.05}
