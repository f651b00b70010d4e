# Only force_closure takes parameters; manipulability takes none.
kind: task
name: touch
hand: support/hand.yaml
object: support/object.yaml
contacts:
  - {hand: finger.tip, object: block.top}
quality:
  criteria:
    - {index: manipulability, parameters: {mu: 1}, threshold: 0, weight: 1}
