# hostile24 c6: goal 1.6 cm sideways of the start (same heading), open 40 m box; rot 129.7 deg, offset (-25, 42); witness 1 direction change(s)
name: degen_1
units: {length: meter, angle: degree}
vehicle:
  wheelbase: 2.739838964544378
  length: 4.649236897982741
  width: 1.8603993029746655
  rear_overhang: 0.99831374438126
  trailers: []
start: {x: -24.599884943157324, y: 42.20865458709106, steer: 0.0, heading: [129.67108389439443]}
goal:  {x: -24.612520300009677, y: 42.19817527932398, steer: 0.0, heading: [129.67108389439443]}
limits:
  steer: 34.9570651161842
room: {polygon: [[3.5621403737308484, 39.58180665640501], [-21.97303701247127, 70.37067990397924], [-52.7619102600455, 44.835502517777115], [-27.226732873843375, 14.046629270202889]]}
planner:
  clearance_margin: 0.0726030054271541
