use: support/no_such_base.yaml
name: derived
