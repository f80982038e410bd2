# Two arms of reach 6, 18 apart. The two-arm bar starts in the middle, where each arm reaches
# one of its grasp points, but its goal is near the left arm: the left arm reaches the grasp at
# x = 2.5 and nothing reaches the one at x = 9.5, so the goal is not graspable. The one-arm puck
# next to it is graspable by the left arm alone.
name: two_arm_goal_one_arm
workspace: {min: [0, 0], max: [20, 12]}

arms:
  - name: left
    base: [1, 6]
    links: [3, 3]
    link_width: 0.2
    rest: [1.5708, 2.8, 0]
  - name: right
    base: [19, 6]
    links: [3, 3]
    link_width: 0.2
    rest: [-1.5708, 2.8, 0]

objects:
  - name: bar
    polygon: [[-4, -0.3], [4, -0.3], [4, 0.3], [-4, 0.3]]
    arms_required: 2
    grasps: [[-3.5, 0], [3.5, 0]]
    initial: [10, 6, 0]
    goal: [6, 6, 0]
  - name: puck
    polygon: [[-0.25, -0.25], [0.25, -0.25], [0.25, 0.25], [-0.25, 0.25]]
    arms_required: 1
    grasps: [[0, 0]]
    initial: [3, 3, 0]
    goal: [2.5, 8, 0]
