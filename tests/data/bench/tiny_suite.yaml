# A small OMPL suite for the tests: two queries, two planners, two runs each.
name: tiny
kind: ompl
runs: 2
time_limit: 2.0
seed: 3
planners: [pf, {type: RRTConnect, label: rrtc}]
queries:
  - {scene: ../../../scenes/koga1992.yaml, object: OBJ_3}
  - {scene: ../../../scenes/koga1992.yaml, arm: ARM_1, goal: {grasp: OBJ_3, pose: initial}}
