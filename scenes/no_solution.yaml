# The goal is sealed inside a closed box of obstacles: the goal itself is free and graspable, so
# the preliminary checks pass, but no path reaches it and `mamp plan` exits 1 saying why.
name: no_solution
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
