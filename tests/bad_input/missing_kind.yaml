name: block
units: {length: mm, angle: deg}
patches: []
