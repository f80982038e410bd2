# One arm, one small object, one obstacle: the plan validator tests build plans for it by hand.
# The arm carries the puck from the left to the right along y = 3, under a thin fence that hangs
# from the top wall at x = 5 (thin on purpose: it must be found between frames too).
name: plan_one_arm
workspace: {min: [0, 0], max: [10, 7]}

obstacles:
  - name: fence
    polygon: [[4.95, 4.2], [5.05, 4.2], [5.05, 7], [4.95, 7]]

arms:
  - name: arm
    base: [5, 0.5]
    links: [3, 3]
    link_width: 0.2
    rest: [1.5708, 2.8, 0]

objects:
  - name: puck
    polygon: [[-0.3, -0.3], [0.3, -0.3], [0.3, 0.3], [-0.3, 0.3]]
    arms_required: 1
    grasps: [[0.1, 0]]
    initial: [3, 3, 0]
    goal: [7, 3, 0.5]
