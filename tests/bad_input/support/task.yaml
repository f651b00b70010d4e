# A valid task over the shared hand and object.
kind: task
name: mini.touch
hand: hand.yaml
object: object.yaml
contacts:
  - {hand: finger.tip, object: block.top}
