# Every quality index is 0 or more: a negative threshold excludes nothing.
kind: task
name: touch
hand: support/hand.yaml
object: support/object.yaml
contacts:
  - {hand: finger.tip, object: block.top}
quality:
  criteria:
    - {index: manipulability, threshold: -3, weight: 1}
