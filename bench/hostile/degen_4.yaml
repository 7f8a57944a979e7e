# hostile24 c6: car+trailer goal 3.2 cm from the start after a forward arc and a straight reverse (headings differ by 0.04/-0.02 deg), in a box just around the vehicle (+43 cm each side); rot 19.5 deg, offset (39, 20); witness 2 direction change(s)
name: degen_4
units: {length: meter, angle: degree}
vehicle:
  wheelbase: 3.1351267115279815
  length: 5.035126711527981
  width: 1.9
  rear_overhang: 1.0
  trailers:
    - {hitch_offset: 1.15, hitch_to_axle: 2.574690434651917, length: 3.6781291923598816, width: 1.9}
start: {x: 39.266762216128114, y: 20.01044948240211, steer: 0.0, heading: [19.50725386155075, 19.50725386155075]}
goal:  {x: 39.29721423579281, y: 20.02106695981262, steer: 0.0, heading: [19.54782051319865, 19.483581435034342]}
limits:
  steer: 37.159030987862366
  jackknife: [57.955443041323804]
room: {polygon: [[34.263923484420154, 16.626394487118006], [45.246987193438706, 20.51726626548645], [44.214182967053944, 23.432642372299213], [33.23111925803539, 19.541770593930767]]}
planner:
  clearance_margin: 0.07956404710632292
