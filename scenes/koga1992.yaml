# A reconstruction of the setting of Koga, Lastennet, Latombe and Li, "Multi-Arm Manipulation
# Planning" (1992), Figs. 1-2, from the paper's text (the figures are not available).
#
# Two identical 3R arms rest along the walls at the bottom-left (ARM_1) and top-right (ARM_2)
# corners. Three feeders on the left deliver OBJ_1 (top, one arm), OBJ_2 (centre, long, two arms)
# and OBJ_3 (bottom, one arm). The goals lie in a dead-end corridor along the top right:
#  - OBJ_3 deepest: out of ARM_1's reach, while its feeder is out of ARM_2's, so it is handed over;
#  - OBJ_1 in the middle of the corridor: once there, nothing can pass it to the deep end;
#  - OBJ_2 across the corridor's mouth, turned end for end: ARM_2 cannot reach its left grasp at
#    the feeder and ARM_1 cannot reach that grasp at the goal, so the arms must swap grasps.
# Hence the only valid manipulation sequence is OBJ_3, OBJ_1, OBJ_2, as in the paper.
name: koga1992
workspace: {min: [0, 0], max: [20, 14]}

obstacles:
  - name: corridor_floor
    polygon: [[8, 9.5], [20, 9.5], [20, 10.5], [8, 10.5]]
  - name: feeder_rail_top
    polygon: [[0, 9.8], [1.2, 9.8], [1.2, 10.2], [0, 10.2]]
  - name: feeder_rail_bottom
    polygon: [[0, 4.8], [1.2, 4.8], [1.2, 5.2], [0, 5.2]]
  - name: block_a
    polygon: [[9.5, 1.5], [12.5, 1.5], [12.5, 4.5], [11, 5.5], [9.5, 4.5]]
  - name: block_b
    polygon: [[14.5, 3], [18, 3], [18, 7.5], [16.5, 7.5], [16.5, 5], [14.5, 5]]

arms:
  - name: ARM_1
    base: [1, 1]
    links: [8.5, 8.5]
    link_width: 0.4
    rest: [1.5708, -2.9916, 0]     # up the left wall, folded back
  - name: ARM_2
    base: [19, 13]
    links: [8.5, 8.5]
    link_width: 0.4
    rest: [-1.5708, -2.9916, 0]    # down the right wall, folded back

objects:
  - name: OBJ_1
    polygon: [[-0.75, -0.75], [0.75, -0.75], [0.75, 0.75], [-0.75, 0.75]]
    arms_required: 1
    grasps: [[0, 0]]
    initial: [2.5, 12, 0]
    goal: [16.3, 12.25, 0]
  - name: OBJ_2
    polygon: [[-2.5, -0.5], [2.5, -0.5], [2.5, 0.5], [-2.5, 0.5]]
    arms_required: 2
    grasps: [[-2.1, 0], [2.1, 0]]
    initial: [3.5, 7.5, 0]
    goal: [12.5, 12.25, 3.14159265]
  - name: OBJ_3
    polygon: [[-0.8, -0.75], [0.8, -0.75], [0.8, 0.75], [0.2, 0.75], [0.2, 0.35], [-0.2, 0.35],
              [-0.2, 0.75], [-0.8, 0.75]]
    arms_required: 1
    grasps: [[0, -0.2]]
    initial: [2.5, 3, 0]
    goal: [18.5, 12.25, 0]

planning: {}
