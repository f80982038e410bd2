# The smallest manipulation: one arm moves one block around a wall to its goal.
name: one_arm
workspace: {min: [0, 0], max: [10, 8]}
obstacles:
  - name: wall
    polygon: [[4.6, 1.5], [5.4, 1.5], [5.4, 5.5], [4.6, 5.5]]
arms:
  - name: ARM_1
    base: [5, 7.2]
    links: [3.6, 3.2]
    link_width: 0.3
    rest: [3.1416, 0.6, 0]
objects:
  - name: BLOCK
    polygon: [[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]]
    arms_required: 1
    grasps: [[0, 0]]
    initial: [2.5, 2.5, 0]
    goal: [7.5, 2.5, 1.5708]
