# Thesis Table 3.2, teapot "lid lifting" (2 contacts, slightly constrained; thesis 219 variables,
# 209 equations, dimension 17): index and thumb pinch the knob from opposite sides (quadrants
# 90-180 and 270-360 deg about the pot's axis), on the band around its widest part.
kind: task
name: teapot.lid_lifting
description: "Lid lifting: the lid must be pulled up through its knob using the index finger and the thumb."
hand: hands/sah.yaml
object: objects/teapot.yaml
contacts:
  - {hand: index.tip, object: knob.q2}
  - {hand: thumb.tip, object: knob.q4}
quality:
  # A two-point pinch: force closure reported, not required (see scalpel/upholding.yaml).
  combination: serial
  criteria:
    - {index: force_closure, parameters: {mu: 1, cone_generators: 8}, threshold: 0, weight: 0}
    - {index: manipulability, threshold: 0, weight: 1}
stages:
  solve: {sigma: 0.1, order: depth_first}
