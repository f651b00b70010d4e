kind: object
name: block
units: {lenght: mm, angle: deg}
patches: []
