kind: hand
name: broken
units: {length: mm, angle: deg}
links: [palm, finger
joints: []
