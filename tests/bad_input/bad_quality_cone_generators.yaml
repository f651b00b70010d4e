# A friction cone of at most 16 edges (the wrench hull grows steeply with more).
kind: task
name: touch
hand: support/hand.yaml
object: support/object.yaml
contacts:
  - {hand: finger.tip, object: block.top}
quality:
  criteria:
    - {index: force_closure, parameters: {mu: 1, cone_generators: 64}, threshold: 0.2}
