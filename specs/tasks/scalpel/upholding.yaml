# Thesis Table 3.2, scalpel "upholding" (2 contacts, slightly constrained; thesis system 219
# variables, 209 equations, dimension 17): a precision pinch on the handle's flat faces.
kind: task
name: scalpel.upholding
description: "Upholding: pick the scalpel up using the index finger and the thumb."
hand: hands/sah.yaml
object: objects/scalpel.yaml
contacts:
  - {hand: index.tip, object: handle.left}
  - {hand: thumb.tip, object: handle.right}
quality:
  # Two point contacts with friction cannot resist torques about the line joining them, so
  # force closure is reported but not required (threshold 0); the pinch is ranked by
  # manipulability.
  combination: serial
  criteria:
    - {index: force_closure, parameters: {mu: 1, cone_generators: 8}, threshold: 0, weight: 0}
    - {index: manipulability, threshold: 0, weight: 1}
stages:
  solve: {sigma: 0.1, order: depth_first}
