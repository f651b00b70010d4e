kind: task
name: touch
units: {length: mm, angle: deg}
hand:
  use: support/universal_hand.yaml
  override:
    joints:
      - name: knuckle
        angles:
          - {name: flx, limits: [0, 60]}
object: support/object.yaml
contacts:
  - {hand: finger.tip, object: block.top}
