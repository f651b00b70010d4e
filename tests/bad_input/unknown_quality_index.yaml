kind: task
name: touch
hand: support/hand.yaml
object: support/object.yaml
contacts:
  - {hand: finger.tip, object: block.top}
quality:
  criteria:
    - {index: force_closur, threshold: 0.2}
