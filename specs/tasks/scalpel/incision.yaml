# Thesis Table 3.2, scalpel "incision" (4 contacts, highly constrained; thesis 331 variables,
# 324 equations, dimension 18), the pencil (tripod) grasp of Fig. 3.1: the index finger presses
# on the blade's back, the thumb pad and the middle finger hold the handle's two faces near the
# blade, and the handle's rear rests on the hand between thumb and index.
#
# Deviations from the table's wording ("two fingers, the thumb, and the palm"), both forced by
# our SA hand model and both documented in specs/hands/sah.yaml:
#  - The middle finger touches with the radial side of its distal phalanx (middle.radial), as
#    in a human tripod grip: with its pad on the face opposite the thumb, the index and middle
#    pad normals must be perpendicular, which only a handle lying across the palm allows.
#  - The handle's far end (the handle.end line) rests on the palmar side of the thumb's
#    proximal phalanx (thumb.web), not on the palm: with the three finger contacts held, the
#    far end stays 30 mm or more from every palm surface. The literal design, with the handle's
#    top edge on the palm's web, is proven infeasible for this hand:
#    examples/infeasible/scalpel_incision_palm_web.yaml. About 100 other designs with a palm
#    contact (faces, edges, lines, new patches on the palm's radial edge) were proven
#    infeasible or not found within 30-60 s.
# In the object frame (+y the blade's back, +z the "left" face) a right hand with the index on
# the back has the thumb on the right face and the middle finger on the left one. Regions: s
# runs along the handle from its far end (0) to the blade end (1).
kind: task
name: scalpel.incision
description: "Incision: a pencil-like grasp using two fingers and the thumb, the handle's end resting on the thumb."
hand: hands/sah.yaml
object: objects/scalpel.yaml
contacts:
  - {hand: index.tip, object: blade.spine}
  - {hand: thumb.tip, object: handle.right, region: {s: [0.4, 1]}}
  - {hand: middle.radial, object: handle.left, region: {s: [0.3, 1]}}
  - {hand: thumb.web, object: handle.end}
quality:
  combination: serial
  criteria:
    - {index: force_closure, parameters: {mu: 1, cone_generators: 8}, threshold: 0.2, weight: 0}
    - {index: manipulability, threshold: 0, weight: 1}
stages:
  solve: {sigma: 0.1, order: depth_first}
