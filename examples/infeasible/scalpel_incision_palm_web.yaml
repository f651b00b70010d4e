# Infeasible on purpose, and proven so: our first design of the thesis's scalpel "incision"
# (Table 3.2, Fig. 3.1), read literally: the index finger pressing on the blade's back, thumb
# and middle fingertip pads on the handle's two faces near the blade, and the handle's top edge
# on the palm's web (palm.web). Two flat patches in contact have opposed normals, so the handle's
# top edge on the palm turns the blade's back (the same +y side) towards the palm too: the index
# pad would have to sit between blade and palm. The solve stage proves it in a few milliseconds
# (exit status 3). specs/tasks/scalpel/incision.yaml is the pencil grasp the SA hand can make.
kind: task
name: infeasible.scalpel_incision_palm_web
description: "Incision read literally: handle's top edge on the palm's web (infeasible for the SA hand)."
hand: ../../specs/hands/sah.yaml
object: ../../specs/objects/scalpel.yaml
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
