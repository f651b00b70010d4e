kind: hnad
name: mini
links: [palm]
