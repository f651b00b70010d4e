kind: task
name: reach
units: {length: mm, angle: deg}
hand: support/hand.yaml
object: support/object.yaml
contacts:
  - {hand: finger.tip, object: block.top}
stages:
  plan:
    postures: support
