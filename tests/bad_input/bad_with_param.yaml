kind: task
name: touch
hand: {use: support/param_hand.yaml, with: {fingr_length: 30}}
object: support/object.yaml
contacts:
  - {hand: finger.tip, object: block.top}
