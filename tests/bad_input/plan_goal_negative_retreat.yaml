kind: task
name: reach
units: {length: mm, angle: deg}
hand: support/hand.yaml
object: support/object.yaml
contacts:
  - {hand: finger.tip, object: block.top}
stages:
  plan:
    goal: {hand: {knuckle: 5}, palm: {position: [0, 0, 100]}, retreat: -20}
