kind: task
name: touch
hand: support/hand.yaml
object: support/object.yaml
contacts: []
