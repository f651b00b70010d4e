kind: object
units: {length: mm, angle: deg}
patches: []
