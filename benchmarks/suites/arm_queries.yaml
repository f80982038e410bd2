# Suite 2: arm transit queries, one arm moving from rest to a grasp, the other arms at rest.
name: arm_queries
kind: ompl
runs: 10
time_limit: 5.0
seed: 1
planners: [pf, RRTConnect, RRT, PRM, LazyPRM, KPIECE1, BKPIECE1, EST, BITstar, FMT]
queries:
  - {scene: ../../scenes/koga1992.yaml, arm: ARM_1, goal: {grasp: OBJ_3, pose: initial}}
  - {scene: ../../scenes/koga1992.yaml, arm: ARM_1, goal: {grasp: OBJ_2, pose: initial}}
  - {scene: ../../scenes/koga1992.yaml, arm: ARM_1, goal: {grasp: OBJ_2, pose: goal}}
  - {scene: ../../scenes/koga1992.yaml, arm: ARM_2, goal: {grasp: OBJ_1, pose: initial}}
  - {scene: ../../scenes/koga1992.yaml, arm: ARM_2, goal: {grasp: OBJ_3, pose: goal}}
  - {scene: ../../scenes/two_arm_carry.yaml, arm: ARM_1, goal: {grasp: BEAM, pose: goal}}
  - {scene: ../../scenes/three_arm_relay.yaml, arm: ARM_3, goal: {grasp: BLOCK, pose: goal}}
  - {scene: ../../scenes/shared_middle.yaml, arm: ARM_2, goal: {grasp: RIGHT, pose: goal}}
