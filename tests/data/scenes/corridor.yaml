# A square block must thread a narrow, bending corridor (object-only; no arms).
name: corridor
workspace: {min: [0, 0], max: [12, 6]}
obstacles:
  - name: lower_wall
    polygon: [[0, 0], [7, 0], [7, 2.4], [0, 2.4]]
  - name: upper_wall
    polygon: [[0, 3.6], [5, 3.6], [5, 6], [0, 6]]
  - name: inner_block
    polygon: [[8.2, 0], [12, 0], [12, 4.6], [8.2, 4.6]]
objects:
  - name: block
    polygon: [[-0.4, -0.4], [0.4, -0.4], [0.4, 0.4], [-0.4, 0.4]]
    arms_required: 1
    grasps: [[0, 0]]
    initial: [0.6, 3.0, 0]
    goal: [11.3, 5.3, 1.5708]
