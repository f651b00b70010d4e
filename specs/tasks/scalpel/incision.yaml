# Thesis Table 3.2, scalpel "incision" (4 contacts, highly constrained; thesis 331 variables,
# 324 equations, dimension 18), the grasp of Fig. 3.1: a pencil-like grasp with the index finger
# pressing on the blade's back, thumb and middle finger on the two faces near the blade, and the
# handle's far end resting on the web between thumb and index. Regions: s runs along the handle
# from its far end (0) to the blade end (1).
kind: task
name: scalpel.incision
description: "Incision: a pencil-like grasp using two fingers, the thumb, and the palm."
hand: hands/sah.yaml
object: objects/scalpel.yaml
contacts:
  - {hand: index.tip, object: blade.spine}
  - {hand: thumb.tip, object: handle.left, region: {s: [0.7, 1]}}
  - {hand: middle.tip, object: handle.right, region: {s: [0.7, 1]}}
  - {hand: palm.web, object: handle.top, region: {s: [0, 0.5]}}
quality:
  combination: serial
  criteria:
    - {index: force_closure, parameters: {mu: 1, cone_generators: 8}, threshold: 0.2, weight: 0}
    - {index: manipulability, threshold: 0, weight: 1}
stages:
  solve: {sigma: 0.1, order: depth_first}
