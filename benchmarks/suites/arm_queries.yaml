# Suite 2: arm transit queries: one arm from rest to a grasp with the other arms at rest (the
# pipeline's transits, mostly straight), and random transits with the other arm in the way.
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
# Transits a planner must search for: the other arm stands in the way, and the straight joint-space
# motion from start to goal is blocked.
random_arm_queries:
  - {scene: ../../scenes/koga1992.yaml, arm: ARM_1, count: 6, seed: 3}
  - {scene: ../../scenes/shared_middle.yaml, arm: ARM_2, count: 4, seed: 5}
