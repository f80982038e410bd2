# Suite 4: the whole pipeline (sequencing + arm planning + parallelization) per planner
# configuration, on every bundled scene that has a plan. Each run is seeded with seed + run index.
name: pipeline
kind: pipeline
runs: 5
seed: 1
scenes:
  - ../../scenes/koga1992.yaml
  - ../../scenes/one_arm.yaml
  - ../../scenes/handoff.yaml
  - ../../scenes/two_arm_carry.yaml
  - ../../scenes/three_arm_relay.yaml
  - ../../scenes/forced_order.yaml
  - ../../scenes/parallel_arms.yaml
  - ../../scenes/shared_middle.yaml
configs:
  - {label: pf, file: ../../configs/pf.yaml}
  - {label: RRTConnect, file: ../../configs/rrtconnect.yaml}
