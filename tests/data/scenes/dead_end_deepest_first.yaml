# scenes/relay_dead_end.yaml's eight boxes listed DEEPEST first: the worst listing for the
# backward sequencer. The goals lie in a dead-end corridor, so only S1, S2, ..., S8 works; the
# search tries each later object last first and rejects 7 + 6 + ... + 1 = 28 orders, every one a
# proof (pf's certified search), before it finds it: 36 object queries in all.
name: dead_end_deepest_first
workspace: {min: [0, 0], max: [24, 12]}
obstacles:
  - name: corridor_wall
    polygon: [[11, 8.4], [24, 8.4], [24, 8.9], [11, 8.9]]
arms:
  - name: ARM_1
    base: [1, 6]
    links: [7.2, 7.2]
    link_width: 0.3
    rest: [1.5708, -2.95, 0]
  - name: ARM_2
    base: [23, 6]
    links: [5.5, 5.5]
    link_width: 0.3
    rest: [-1.5708, 2.95, 0]
objects:
  - name: S1
    polygon: [[-0.6, -0.6], [0.6, -0.6], [0.6, 0.6], [-0.6, 0.6]]
    arms_required: 1
    grasps: [[-0.35, 0], [0.35, 0]]
    initial: [2.20, 1.30, 0]
    goal: [23.00, 10.5, 0]
  - name: S2
    polygon: [[-0.6, -0.6], [0.6, -0.6], [0.6, 0.6], [-0.6, 0.6]]
    arms_required: 1
    grasps: [[-0.35, 0], [0.35, 0]]
    initial: [3.90, 1.30, 0]
    goal: [21.50, 10.5, 0]
  - name: S3
    polygon: [[-0.6, -0.6], [0.6, -0.6], [0.6, 0.6], [-0.6, 0.6]]
    arms_required: 1
    grasps: [[-0.35, 0], [0.35, 0]]
    initial: [5.60, 1.30, 0]
    goal: [20.00, 10.5, 0]
  - name: S4
    polygon: [[-0.6, -0.6], [0.6, -0.6], [0.6, 0.6], [-0.6, 0.6]]
    arms_required: 1
    grasps: [[-0.35, 0], [0.35, 0]]
    initial: [7.30, 1.30, 0]
    goal: [18.50, 10.5, 0]
  - name: S5
    polygon: [[-0.6, -0.6], [0.6, -0.6], [0.6, 0.6], [-0.6, 0.6]]
    arms_required: 1
    grasps: [[-0.35, 0], [0.35, 0]]
    initial: [2.20, 3.20, 0]
    goal: [17.00, 10.5, 0]
  - name: S6
    polygon: [[-0.6, -0.6], [0.6, -0.6], [0.6, 0.6], [-0.6, 0.6]]
    arms_required: 1
    grasps: [[-0.35, 0], [0.35, 0]]
    initial: [3.90, 3.20, 0]
    goal: [15.50, 10.5, 0]
  - name: S7
    polygon: [[-0.6, -0.6], [0.6, -0.6], [0.6, 0.6], [-0.6, 0.6]]
    arms_required: 1
    grasps: [[-0.35, 0], [0.35, 0]]
    initial: [5.60, 3.20, 0]
    goal: [14.00, 10.5, 0]
  - name: S8
    polygon: [[-0.6, -0.6], [0.6, -0.6], [0.6, 0.6], [-0.6, 0.6]]
    arms_required: 1
    grasps: [[-0.35, 0], [0.35, 0]]
    initial: [7.30, 3.20, 0]
    goal: [12.50, 10.5, 0]
