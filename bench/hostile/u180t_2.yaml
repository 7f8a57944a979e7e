# car + 2.5 m trailer turning 180 deg by forward-reverse-forward in a box 15.0 x 11.2 m slid round the witness; steer 33.7, jackknife 72.3; witness 2 cusp(s), length 20.99 m, min clearance 0.1440 m (margin 0.050), rot 15.8 deg, offset (-34, -22), unit millimeter
name: u180t_2
units: {length: millimeter, angle: degree}
vehicle:
  wheelbase: 2928.9544693514563
  length: 4828.954469351457
  width: 1850.0
  rear_overhang: 1000.0
  trailers:
    - {hitch_offset: 1078.6634341823872, hitch_to_axle: 1864.6269326532652, length: 2486.1692435376867, width: 1799.5515547583034}
start: {x: -33907.720555313164, y: -22005.74874898341, steer: 0.0, heading: [15.826638573636341, 15.826638573636341]}
goal:  {x: -37980.931402486545, y: -15222.244729335891, steer: 0.0, heading: [195.84577489501615, 191.94283083806047]}
limits: {steer: 33.65182735914814, jackknife: [72.25908332921226]}
room: {polygon: [[-39449.340291818575, -24883.69449639178], [-25057.744228886317, -20804.05547567795], [-28103.33230026912, -10060.243811243748], [-42494.928363201376, -14139.882831957584]]}
planner: {clearance_margin: 50.0}
