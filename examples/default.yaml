# The bundled default example: the SA hand picks a scalpel up between index finger and thumb
# (the "upholding" task of thesis Table 3.2, two contacts). Self-contained: it names the hand
# and object files relative to this file.
kind: task
name: default
description: "Pick the scalpel up with the index finger and the thumb on the two faces of its handle."
hand: ../specs/hands/sah.yaml
object: ../specs/objects/scalpel.yaml
contacts:
  - {hand: index.tip, object: handle.left}
  - {hand: thumb.tip, object: handle.right}
quality:
  combination: serial
  criteria:
    - {index: force_closure, parameters: {mu: 1, cone_generators: 8}, threshold: 0, weight: 0}
    - {index: manipulability, threshold: 0, weight: 1}
stages:
  solve: {sigma: 0.1, order: depth_first}
