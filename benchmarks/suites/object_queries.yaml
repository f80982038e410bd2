# Suite 1: object queries. Every feasible object query of koga1992 in its sequencing context
# (the object moving with the listed objects at their goals and the others at their initial
# poses), graspability-constrained variants (the arm-planning stage's queries), two test scenes,
# the two-arm beam of scenes/two_arm_carry.yaml, seeded random-polygon worlds, and the OMPL.app
# planar problems when --omplapp DIR is given.
name: object_queries
kind: ompl
runs: 10
time_limit: 5.0
seed: 1
planners: [pf, RRTConnect, RRT, PRM, LazyPRM, KPIECE1, BKPIECE1, EST, BITstar, FMT]
queries:
  - {scene: ../../scenes/koga1992.yaml, object: OBJ_1}
  - {scene: ../../scenes/koga1992.yaml, object: OBJ_1, at_goal: [OBJ_3]}
  - {scene: ../../scenes/koga1992.yaml, object: OBJ_2}
  - {scene: ../../scenes/koga1992.yaml, object: OBJ_2, at_goal: [OBJ_1]}
  - {scene: ../../scenes/koga1992.yaml, object: OBJ_2, at_goal: [OBJ_3]}
  - {scene: ../../scenes/koga1992.yaml, object: OBJ_2, at_goal: [OBJ_1, OBJ_3]}
  - {scene: ../../scenes/koga1992.yaml, object: OBJ_3}
  - {scene: ../../scenes/koga1992.yaml, object: OBJ_3, graspable: true}
  - {scene: ../../scenes/koga1992.yaml, object: OBJ_1, at_goal: [OBJ_3], graspable: true}
  - {scene: ../../scenes/koga1992.yaml, object: OBJ_2, at_goal: [OBJ_1, OBJ_3], graspable: true}
  - {scene: ../../tests/data/scenes/corridor.yaml, object: block}
  - {scene: ../../tests/data/scenes/bugtrap.yaml, object: rod}
  # A beam whose two ends can each pass the block: a well of the workspace potential.
  - {scene: ../../scenes/two_arm_carry.yaml, object: BEAM}
random_worlds: {count: 4, seed: 11, obstacles: 12}
omplapp: [Maze_planar.cfg, BugTrap_planar.cfg]
