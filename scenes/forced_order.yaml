# A dead-end corridor: FIRST's goal is near the mouth, SECOND's at the far end. Placing FIRST first
# would seal SECOND out, so the only valid order is SECOND, then FIRST (the reverse of the file).
name: forced_order
workspace: {min: [0, 0], max: [13, 8]}
obstacles:
  - name: corridor_roof
    polygon: [[3.5, 3.0], [13, 3.0], [13, 3.5], [3.5, 3.5]]
  - name: corridor_floor
    polygon: [[3.5, 0], [13, 0], [13, 0.6], [3.5, 0.6]]
arms:
  - name: ARM_1
    base: [7.5, 6.5]
    links: [3.8, 3.6]
    link_width: 0.3
    rest: [3.1416, 2.9, 0]
objects:
  - name: FIRST
    polygon: [[-0.6, -0.6], [0.6, -0.6], [0.6, 0.6], [-0.6, 0.6]]
    arms_required: 1
    grasps: [[0, 0]]
    initial: [2, 6.5, 0]
    goal: [6.5, 1.8, 0]
  - name: SECOND
    polygon: [[-0.6, -0.6], [0.6, -0.6], [0.6, 0.6], [-0.6, 0.6]]
    arms_required: 1
    grasps: [[0, 0]]
    initial: [2, 4.5, 0]
    goal: [11.2, 1.8, 0]
