# car + 2.2 m trailer (train 6.9 m) turning round (K-turn) in a street 10.66 m wide = 1.55 x train; steer 33.4, jackknife 82.1; witness 8 cusp(s), length 48.13 m, min clearance 0.0644 m (margin 0.050), rot 118.2 deg, offset (7, -21), unit foot
name: tkturn_0
units: {length: foot, angle: degree}
vehicle:
  wheelbase: 9.751219162415929
  length: 15.40705731045641
  width: 5.773775723634826
  rear_overhang: 3.57261656977259
  trailers:
    - {hitch_offset: 3.480662472630547, hitch_to_axle: 5.663716827766666, length: 7.255985229275526, width: 5.939573370093751}
start: {x: 24.58408491737417, y: -67.58655604294388, steer: 0.0, heading: [118.18541726269672, 118.18541726269672]}
goal:  {x: 41.08856144080868, y: -117.20428034023583, steer: 0.0, heading: [298.3009051731091, 296.8696749729379]}
limits: {steer: 33.3780044301079, jackknife: [82.10787969470785]}
room: {polygon: [[70.13620192759211, -119.12241693764133], [24.1117987813626, -33.234785392235885], [-6.724974111872959, -49.759214367980746], [39.29942903435655, -135.6468459133862]]}
planner: {clearance_margin: 0.16404199475065617}
