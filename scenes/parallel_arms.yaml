# Two arms that can never meet, each with its own block: their transports can run side by side.
name: parallel_arms
workspace: {min: [0, 0], max: [22, 8]}
obstacles:
  - name: divider
    polygon: [[10.5, 0], [11.5, 0], [11.5, 8], [10.5, 8]]
arms:
  - name: ARM_1
    base: [4, 7.2]
    links: [3, 2.8]
    link_width: 0.3
    rest: [3.1416, 0.6, 0]
  - name: ARM_2
    base: [18, 7.2]
    links: [3, 2.8]
    link_width: 0.3
    rest: [0, -0.6, 0]
objects:
  - name: LEFT
    polygon: [[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]]
    arms_required: 1
    grasps: [[0, 0]]
    initial: [1.8, 2.5, 0]
    goal: [7.5, 3.5, 0.8]
  - name: RIGHT
    polygon: [[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]]
    arms_required: 1
    grasps: [[0, 0]]
    initial: [15, 3.5, 0]
    goal: [20.2, 2.5, -0.8]
