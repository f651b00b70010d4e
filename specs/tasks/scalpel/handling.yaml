# Thesis Table 3.2, scalpel "handling" (3 contacts, moderately constrained; thesis 243 variables,
# 235 equations, dimension 16): the handle held delicately between the thumb and the middle
# finger near the blade, its far end resting across the palm. Regions: s runs along the handle
# from its far end (0) to the blade end (1).
kind: task
name: scalpel.handling
description: "Handling: handle the scalpel delicately using the middle finger, the thumb, and the palm."
hand: hands/sah.yaml
object: objects/scalpel.yaml
contacts:
  - {hand: thumb.tip, object: handle.left, region: {s: [0.5, 1]}}
  - {hand: middle.tip, object: handle.right, region: {s: [0.5, 1]}}
  - {hand: palm.center, object: handle.top, region: {s: [0, 0.4]}}
quality:
  combination: serial
  criteria:
    - {index: force_closure, parameters: {mu: 1, cone_generators: 8}, threshold: 0.2, weight: 0}
    - {index: manipulability, threshold: 0, weight: 1}
stages:
  solve: {sigma: 0.1, order: depth_first}
