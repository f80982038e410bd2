name: tiny_pipeline
kind: pipeline
runs: 2
seed: 5
scenes: [../../../scenes/handoff.yaml, ../../../scenes/forced_order.yaml]
configs:
  - {label: pf, file: ../../../configs/pf.yaml}
