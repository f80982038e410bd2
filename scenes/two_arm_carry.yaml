# A long beam that needs two arms, carried around an obstacle.
name: two_arm_carry
workspace: {min: [0, 0], max: [14, 9]}
obstacles:
  - name: block
    polygon: [[5.5, 3.6], [8.5, 3.6], [8.5, 5.0], [5.5, 5.0]]
arms:
  - name: ARM_1
    base: [1, 1]
    links: [5, 4.5]
    link_width: 0.3
    rest: [1.5708, 2.95, 0]     # up the left wall, folded back
  - name: ARM_2
    base: [13, 1]
    links: [5, 4.5]
    link_width: 0.3
    rest: [1.5708, -2.95, 0]    # up the right wall, folded back
objects:
  - name: BEAM
    polygon: [[-2.2, -0.3], [2.2, -0.3], [2.2, 0.3], [-2.2, 0.3]]
    arms_required: 2
    grasps: [[-1.8, 0], [1.8, 0]]
    initial: [7, 2.5, 0]
    goal: [7, 6.8, 0]
