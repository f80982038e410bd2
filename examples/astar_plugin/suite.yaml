# A small benchmark of the example plugin against pf on two koga1992 queries of OBJ_2:
#   mamp bench examples/astar_plugin/suite.yaml --plugin build-astar/libmamp_astar.so -o out/astar
# writes the OMPL logs, benchmark.db (Planner Arena) and report.md into out/astar.
name: astar_vs_pf
kind: ompl
runs: 3
time_limit: 10
planners:
  - pf
  - astar
  - {type: astar, weight: 1.0, label: astar_w1}
queries:
  - {scene: ../../scenes/koga1992.yaml, object: OBJ_2, label: koga1992 OBJ_2}
  - {scene: ../../scenes/koga1992.yaml, object: OBJ_2, at_goal: [OBJ_1, OBJ_3], label: koga1992 OBJ_2 with OBJ_1 and OBJ_3 at goals}
