# The paper's configuration: the best-first potential-field planner for object and arm paths.
object_planner: {type: pf, position_cells: 128, theta_cells: 64}
arm_planner: {type: pf, joint_cells: 64}
time_limit: 10.0
