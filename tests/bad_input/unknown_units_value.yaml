kind: object
name: block
units: {length: inch, angle: deg}
patches: []
