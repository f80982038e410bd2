name: tiny_scaling
kind: pipeline
runs: 1
seed: 3
time_limit: 1.0
generated: {objects: [2, 3], arms: [2], scenes: 1, obstacles: 0, pockets: 0}
configs:
  - {label: RRTConnect, file: ../../../configs/rrtconnect.yaml}
