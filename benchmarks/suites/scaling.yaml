# Suite 5: how the whole planner scales with the number of objects and arms, on scenes drawn by
# `mamp generate`'s generator (2 per size: feeders along the left wall, one dead-end pocket, two
# rocks, a quarter of the objects taking two arms, two grasp points per one-arm object). Reports
# the time per stage, the object queries against the sequencer's bound n 2^(n-1), the makespans
# and the ratio of parallel to sequential makespan (report.md), and plots time against the object
# count (scaling.png). A query may take 2 s at most: beyond that it counts as not found. A run's
# search may take 120 s at most: beyond that it stops and counts as no plan found.
name: scaling
kind: pipeline
runs: 1
seed: 1
time_limit: 2.0
search_time_limit: 120
generated:
  objects: [2, 4, 6, 8, 12, 16]
  arms: [2, 3, 4]
  scenes: 2
  obstacles: 2
  pockets: 1
  grasp_points: 2
configs:
  - {label: pf, file: ../../configs/pf.yaml}
  - {label: RRTConnect, file: ../../configs/rrtconnect.yaml}
