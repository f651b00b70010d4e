# Thesis Table 3.2, teapot "transportation" (4 contacts, highly constrained; thesis 312
# variables, 305 equations, dimension 17): the pot carried on the palm, which touches its
# bottom, while the middle and index fingers curl up its -y side (quadrants 270-360 and 180-270
# deg) and the thumb the opposite, +x/+y quadrant (0-90 deg).
# An earlier assignment (middle 0-90, index 90-180, thumb 180-270 deg) found no grasp: with the
# palm on the bottom's first quadrant the thumb would have to reach below the wrist.
kind: task
name: teapot.transportation
description: "Transportation: the palm contacts the bottom of the teapot while the fingers enclose it so that it does not slide out."
hand: hands/sah.yaml
object: objects/teapot.yaml
contacts:
  - {hand: palm.center, object: bottom.q1}
  - {hand: middle.tip, object: body.lower.q4}
  - {hand: index.tip, object: body.lower.q3}
  - {hand: thumb.tip, object: body.lower.q1}
quality:
  combination: serial
  criteria:
    - {index: force_closure, parameters: {mu: 1, cone_generators: 8}, threshold: 0.2, weight: 0}
    - {index: manipulability, threshold: 0, weight: 1}
stages:
  solve: {sigma: 0.1, order: depth_first}
