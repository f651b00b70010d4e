# `override:` is a key of a reference's long form, {use: FILE, override: {...}}; at the top of a
# document it is unknown, and the message says where it goes.
kind: task
name: touch
hand: support/hand.yaml
object: support/object.yaml
override: {name: touch2}
contacts:
  - {hand: finger.tip, object: block.top}
