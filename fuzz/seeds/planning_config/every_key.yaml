# Every key of docs/planners.md once (a seed for planning_config_fuzzer).
object_planner: {type: pf, position_cells: 64, theta_cells: 32, potential: workspace_nf1, arbitration: min_eps_max, epsilon: 0.2, bitmap_cells: 128, direct_connection: 0}
arm_planner: {type: RRTConnect, range: 0.5}
time_limit: 2.5
seed: 7
collision_step: 0.1
clearance: 0.05
simplify: false
max_joint_speed: 1.5
max_step: 0.2
parallelize: true
parallelizer: forward
