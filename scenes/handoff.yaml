# A forced handoff: the block starts where only ARM_1 reaches and ends where only ARM_2 reaches;
# the arms' reaches overlap only in the middle.
name: handoff
workspace: {min: [0, 0], max: [16, 7]}
obstacles:
  - name: pillar
    polygon: [[7.4, 4.8], [8.6, 4.8], [8.6, 7], [7.4, 7]]
arms:
  - name: ARM_1
    base: [1, 5.5]
    links: [4.4, 4.2]
    link_width: 0.3
    rest: [1.5708, 2.9, 0]
  - name: ARM_2
    base: [15, 5.5]
    links: [4.4, 4.2]
    link_width: 0.3
    rest: [1.5708, -2.9, 0]
objects:
  - name: BLOCK
    polygon: [[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]]
    arms_required: 1
    grasps: [[0, 0]]
    initial: [2, 2, 0]
    goal: [14, 2, 0]
