kind: task
name: touch
units: {length: mm, angle: deg}
hand:
  name: inline
  links: [palm]
  patchs: []
object: support/object.yaml
contacts:
  - {hand: finger.tip, object: block.top}
