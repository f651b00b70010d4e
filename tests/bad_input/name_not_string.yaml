kind: object
name: [block, brick]
units: {length: mm, angle: deg}
patches: []
