use: support/param_hand.yaml
with: {finger_lenght: 30}
name: longer
