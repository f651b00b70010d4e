# Thesis Table 3.2, teapot "transportation" (4 contacts, highly constrained; thesis 312
# variables, 305 equations, dimension 17): the pot carried on the palm, which touches its
# bottom, while the middle and index fingers curl up its +y side (quadrants 0-90 and 90-180 deg)
# and the thumb its -x/-y side, clear of spout (+x) and handle (-x).
kind: task
name: teapot.transportation
description: "Transportation: the palm contacts the bottom of the teapot while the fingers enclose it so that it does not slide out."
hand: hands/sah.yaml
object: objects/teapot.yaml
contacts:
  - {hand: palm.center, object: bottom.q1}
  - {hand: middle.tip, object: body.lower.q1}
  - {hand: index.tip, object: body.lower.q2}
  - {hand: thumb.tip, object: body.lower.q3}
quality:
  combination: serial
  criteria:
    - {index: force_closure, parameters: {mu: 1, cone_generators: 8}, threshold: 0.2, weight: 0}
    - {index: manipulability, threshold: 0, weight: 1}
stages:
  solve: {sigma: 0.1, order: depth_first}
