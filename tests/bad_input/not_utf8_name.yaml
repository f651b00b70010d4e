# name: a Latin-1 e-acute (byte 0xE9), as an editor set to Latin-1 writes it: YAML is UTF-8.
kind: task
name: café
hand: support/hand.yaml
object: support/object.yaml
contacts:
  - {hand: finger.tip, object: block.top}
stages:
  solve: {seed: 1}
