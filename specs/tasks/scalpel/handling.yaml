# Thesis Table 3.2, scalpel "handling" (3 contacts, moderately constrained; thesis 243 variables,
# 235 equations, dimension 16): the handle held delicately between the thumb and the middle
# finger near the blade, its far end resting on the palm (handle.end is the line across the
# end face, so the handle may stand at any angle to the palm). Regions: s runs along the handle
# from its far end (0) to the blade end (1).
# Laying the handle flat on the palm instead (palm on a face or edge, for every assignment of
# thumb and middle finger to the other faces) is proven infeasible for this hand: a fingertip
# pad can face the palm only about 55 mm in front of it, and the handle is 2.6 x 9 mm.
# examples/infeasible/scalpel_flat_on_palm.yaml is that variant.
kind: task
name: scalpel.handling
description: "Handling: handle the scalpel delicately using the middle finger, the thumb, and the palm."
hand: hands/sah.yaml
object: objects/scalpel.yaml
contacts:
  - {hand: thumb.tip, object: handle.left, region: {s: [0.5, 1]}}
  - {hand: middle.tip, object: handle.right, region: {s: [0.5, 1]}}
  - {hand: palm.center, object: handle.end}
quality:
  combination: serial
  criteria:
    - {index: force_closure, parameters: {mu: 1, cone_generators: 8}, threshold: 0.2, weight: 0}
    - {index: manipulability, threshold: 0, weight: 1}
stages:
  solve: {sigma: 0.1, order: depth_first}
