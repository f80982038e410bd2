# BLOCK's goal is sealed, as in scenes/no_solution.yaml, and three free blocks come with it. Every
# sequence fails at BLOCK's step, so the search meets the same dead sets under many suffixes:
# `mamp plan` lists replays ("... placed first: no order of them is valid") and exits 1.
name: sealed_goal_among_others
workspace: {min: [0, 0], max: [10, 8]}
obstacles:
  - name: box_left
    polygon: [[5.5, 1.5], [5.9, 1.5], [5.9, 4.5], [5.5, 4.5]]
  - name: box_right
    polygon: [[8.1, 1.5], [8.5, 1.5], [8.5, 4.5], [8.1, 4.5]]
  - name: box_bottom
    polygon: [[5.5, 1.1], [8.5, 1.1], [8.5, 1.5], [5.5, 1.5]]
  - name: box_top
    polygon: [[5.5, 4.5], [8.5, 4.5], [8.5, 4.9], [5.5, 4.9]]
arms:
  - name: ARM_1
    base: [5, 7]
    links: [3.5, 3.2]
    link_width: 0.3
    rest: [3.1416, 0.6, 0]
objects:
  - name: BLOCK
    polygon: [[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]]
    arms_required: 1
    grasps: [[0, 0]]
    initial: [2, 2, 0]
    goal: [7, 3, 0]
  - name: A
    polygon: [[-0.4, -0.4], [0.4, -0.4], [0.4, 0.4], [-0.4, 0.4]]
    arms_required: 1
    grasps: [[0, 0]]
    initial: [3, 5.3, 0]
    goal: [4.5, 5.5, 0]
  - name: B
    polygon: [[-0.4, -0.4], [0.4, -0.4], [0.4, 0.4], [-0.4, 0.4]]
    arms_required: 1
    grasps: [[0, 0]]
    initial: [1, 3.5, 0]
    goal: [3, 3.5, 0]
  - name: C
    polygon: [[-0.4, -0.4], [0.4, -0.4], [0.4, 0.4], [-0.4, 0.4]]
    arms_required: 1
    grasps: [[0, 0]]
    initial: [9, 6.8, 0]
    goal: [9.2, 5.6, 0]
