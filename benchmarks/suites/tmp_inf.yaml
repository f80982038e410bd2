# Suite 3: infeasible object queries (the goal sealed off). PotentialField proves infeasibility by
# expanding every reachable cell of its grid; sampling planners can only time out, so their
# "time to answer" is the time limit: the report shows that.
name: tmp_inf
kind: ompl
runs: 3
time_limit: 2.0
seed: 1
planners: [pf]
queries:
  - {scene: ../../scenes/koga1992.yaml, object: OBJ_1, at_goal: [OBJ_2]}
  - {scene: ../../scenes/koga1992.yaml, object: OBJ_1, at_goal: [OBJ_2, OBJ_3]}
  - {scene: ../../scenes/koga1992.yaml, object: OBJ_3, at_goal: [OBJ_1]}
  - {scene: ../../scenes/koga1992.yaml, object: OBJ_3, at_goal: [OBJ_2]}
  - {scene: ../../scenes/koga1992.yaml, object: OBJ_3, at_goal: [OBJ_1, OBJ_2]}
  - {scene: ../../scenes/no_solution.yaml, object: BLOCK}
  - {scene: ../../tests/data/scenes/walled_goal.yaml, object: puck}
