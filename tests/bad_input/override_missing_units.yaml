kind: task
name: touch
hand:
  use: support/hand.yaml
  override:
    joints:
      - {name: knuckle, limits: [0, 200]}
object: support/object.yaml
contacts:
  - {hand: finger.tip, object: block.top}
