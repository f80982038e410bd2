# A valid scene whose box has no goal: `mamp check` reports "goal defined" as failed unless a goal
# is given with --goal (box=8,5,0 is clear of the pillar and within reach).
name: no_goal
workspace: {min: [0, 0], max: [10, 10]}

obstacles:
  - name: pillar
    polygon: [[6, 4], [7, 4], [7, 6], [6, 6]]

arms:
  - name: arm
    base: [5, 1]
    links: [3, 3]
    link_width: 0.2
    rest: [1.5708, 2.8, 0]

objects:
  - name: box
    polygon: [[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]]
    arms_required: 1
    grasps: [[0, 0]]
    initial: [3, 5, 0]
