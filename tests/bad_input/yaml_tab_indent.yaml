kind: object
name: block
units: {length: mm, angle: deg}
patches:
	- name: top
