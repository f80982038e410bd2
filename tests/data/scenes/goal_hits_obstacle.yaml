# One arm and one box whose goal overlaps the obstacle 'pillar'; every other check passes.
# `--goal box=8,5,0` moves the goal clear of the pillar, still within the arm's reach.
name: goal_hits_obstacle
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
    goal: [6.5, 5, 0]
