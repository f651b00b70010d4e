kind: hand
name: mini
units: {length: mm, angle: deg}
links: []
