# A patch's parameters are u and v, but a contact region names the object patch's s and t.
kind: task
name: touch
hand: support/hand.yaml
object: support/object.yaml
contacts:
  - {hand: finger.tip, object: block.top, region: {u: [0, 0.5]}}
