kind: task
name: touch
hand: support/hand.yaml
object: support/object.yaml
contacts:
  - {hand: finger.tip, object: block.top}
quality:
  combination: serial
  criteria:
    - {index: manipulability, threshold: 0, weight: -1}
