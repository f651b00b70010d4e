# force_closure takes mu and cone_generators; a misspelt one is an error with a hint.
kind: task
name: touch
hand: support/hand.yaml
object: support/object.yaml
contacts:
  - {hand: finger.tip, object: block.top}
quality:
  criteria:
    - {index: force_closure, parameters: {mu: 1, cone_generator: 8}, threshold: 0.2}
