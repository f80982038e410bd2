# A relay: the block is passed ARM_1 -> ARM_2 -> ARM_3; each arm reaches only its stretch of the
# floor, and neighbouring stretches overlap a little.
name: three_arm_relay
workspace: {min: [0, 0], max: [18, 10]}
obstacles:
  - name: bump
    polygon: [[8.3, 0], [9.7, 0], [9.7, 1.2], [8.3, 1.2]]
arms:
  - name: ARM_1
    base: [2, 6]
    links: [3, 2.5]
    link_width: 0.3
    rest: [1.5708, 2.8, 0]
  - name: ARM_2
    base: [9, 6]
    links: [3, 2.5]
    link_width: 0.3
    rest: [1.5708, 2.8, 0]
  - name: ARM_3
    base: [16, 6]
    links: [3, 2.5]
    link_width: 0.3
    rest: [1.5708, -2.8, 0]
objects:
  - name: BLOCK
    polygon: [[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]]
    arms_required: 1
    grasps: [[0, 0]]
    initial: [2, 3, 0]
    goal: [16, 3, 0]
