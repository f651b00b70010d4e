kind: object
name: block
units: {length: mm, angle: deg}
name: brick
patches: []
