# force_closure's friction coefficient must be positive.
kind: task
name: touch
hand: support/hand.yaml
object: support/object.yaml
contacts:
  - {hand: finger.tip, object: block.top}
quality:
  criteria:
    - {index: force_closure, parameters: {mu: -1, cone_generators: 8}, threshold: 0.2}
