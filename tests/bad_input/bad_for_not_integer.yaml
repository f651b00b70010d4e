kind: hand
name: mini
units: {length: mm, angle: deg}
links:
  - palm
  - {for: {i: [1, 2.5]}, item: "finger${i}"}
