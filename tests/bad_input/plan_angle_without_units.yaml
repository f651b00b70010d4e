kind: task
name: reach
hand: support/hand.yaml
object: support/object.yaml
contacts:
  - {hand: finger.tip, object: block.top}
stages:
  plan:
    start: {hand: {knuckle: 10}}
