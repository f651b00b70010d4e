# A curve patch (degree [1, 0]) has one parameter, s: a region's t would restrict nothing.
kind: task
name: touch
units: {length: mm, angle: deg}
hand: support/hand.yaml
object:
  name: rod
  patches:
    - {name: rod.edge, degree: [1, 0], control_points: [[[0, 0, 10]], [[10, 0, 10]]]}
contacts:
  - {hand: finger.tip, object: rod.edge, region: {s: [0.2, 0.8], t: [0.2, 0.8]}}
