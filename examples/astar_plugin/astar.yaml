# Plans koga1992 with the example plugin's weighted A* for object and arm paths:
#   mamp plan scenes/koga1992.yaml --plugin build-astar/libmamp_astar.so \
#     --config examples/astar_plugin/astar.yaml -o plan.json
object_planner: {type: astar, weight: 1.5}
arm_planner: {type: astar, weight: 1.5}
time_limit: 30
