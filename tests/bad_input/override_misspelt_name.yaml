kind: task
name: touch
units: {length: mm, angle: deg}
hand:
  use: support/hand.yaml
  override:
    joints:
      - {name: knuckel, limits: [0, 45]}
object: support/object.yaml
contacts:
  - {hand: finger.tip, object: block.top}
