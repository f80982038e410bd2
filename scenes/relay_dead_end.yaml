# Eight boxes relayed from ARM_1 to ARM_2 into a dead end (issue 11's shape). The goals lie in a
# corridor 3 high along the top, open on the left, closed by the right wall: the deepest goal
# (S1) must be filled first, S8 at the mouth last. ARM_1 reaches the feeders and the mouth, ARM_2
# the depths, so S1..S6 are handed from ARM_1 to ARM_2 on the way in. Each box has two grasp
# points, so the handoffs happen in the air: ARM_2 takes the far point while ARM_1 still holds the
# near one. Listed mouth first so that the depth-first sequencer finds the order at once.
# (tests/data/scenes/relay_dead_end_one_grasp.yaml: the same with one grasp point per box.)
name: relay_dead_end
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
  - name: S8
    polygon: [[-0.6, -0.6], [0.6, -0.6], [0.6, 0.6], [-0.6, 0.6]]
    arms_required: 1
    grasps: [[-0.35, 0], [0.35, 0]]
    initial: [7.30, 3.20, 0]
    goal: [12.50, 10.5, 0]
  - name: S7
    polygon: [[-0.6, -0.6], [0.6, -0.6], [0.6, 0.6], [-0.6, 0.6]]
    arms_required: 1
    grasps: [[-0.35, 0], [0.35, 0]]
    initial: [5.60, 3.20, 0]
    goal: [14.00, 10.5, 0]
  - name: S6
    polygon: [[-0.6, -0.6], [0.6, -0.6], [0.6, 0.6], [-0.6, 0.6]]
    arms_required: 1
    grasps: [[-0.35, 0], [0.35, 0]]
    initial: [3.90, 3.20, 0]
    goal: [15.50, 10.5, 0]
  - name: S5
    polygon: [[-0.6, -0.6], [0.6, -0.6], [0.6, 0.6], [-0.6, 0.6]]
    arms_required: 1
    grasps: [[-0.35, 0], [0.35, 0]]
    initial: [2.20, 3.20, 0]
    goal: [17.00, 10.5, 0]
  - name: S4
    polygon: [[-0.6, -0.6], [0.6, -0.6], [0.6, 0.6], [-0.6, 0.6]]
    arms_required: 1
    grasps: [[-0.35, 0], [0.35, 0]]
    initial: [7.30, 1.30, 0]
    goal: [18.50, 10.5, 0]
  - name: S3
    polygon: [[-0.6, -0.6], [0.6, -0.6], [0.6, 0.6], [-0.6, 0.6]]
    arms_required: 1
    grasps: [[-0.35, 0], [0.35, 0]]
    initial: [5.60, 1.30, 0]
    goal: [20.00, 10.5, 0]
  - name: S2
    polygon: [[-0.6, -0.6], [0.6, -0.6], [0.6, 0.6], [-0.6, 0.6]]
    arms_required: 1
    grasps: [[-0.35, 0], [0.35, 0]]
    initial: [3.90, 1.30, 0]
    goal: [21.50, 10.5, 0]
  - name: S1
    polygon: [[-0.6, -0.6], [0.6, -0.6], [0.6, 0.6], [-0.6, 0.6]]
    arms_required: 1
    grasps: [[-0.35, 0], [0.35, 0]]
    initial: [2.20, 1.30, 0]
    goal: [23.00, 10.5, 0]
