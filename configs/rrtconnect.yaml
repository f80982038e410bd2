# Object and arm paths with OMPL's RRTConnect instead of the potential-field planner. A sampling
# planner cannot prove a query infeasible, so every failing sequencing query costs the whole
# time limit: keep it short.
object_planner: RRTConnect
arm_planner: RRTConnect
time_limit: 1.0
