# Infeasible on purpose, and proven so: the scalpel's handle (a bar 2.6 x 9 mm) laid flat
# along the palm, its top edge on the palm, while the thumb and the middle finger pinch its two
# faces near the blade. The SA hand's fingertip pads can face the palm only about 55 mm in front
# of it, so no fingertip reaches a face 2.6 mm thick lying on the palm. (This was our first
# design of the thesis's "handling" task; specs/tasks/scalpel/handling.yaml rests the handle's
# end on the palm instead.) The solve stage proves it in well under a second (exit status 3).
kind: task
name: infeasible.scalpel_flat_on_palm
description: "The scalpel flat on the palm, pinched between thumb and middle finger (infeasible)."
hand: ../../specs/hands/sah.yaml
object: ../../specs/objects/scalpel.yaml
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
