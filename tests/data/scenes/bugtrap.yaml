# The start lies inside a U-shaped trap whose mouth faces away from the goal: the potential's
# local minimum sits at the bottom of the U, and the search must fill it to escape.
name: bugtrap
workspace: {min: [0, 0], max: [14, 10]}
obstacles:
  - name: trap
    polygon: [[6, 2], [9, 2], [9, 8], [6, 8], [6, 7.2], [8.2, 7.2], [8.2, 2.8], [6, 2.8]]
objects:
  - name: rod
    polygon: [[-0.9, -0.25], [0.9, -0.25], [0.9, 0.25], [-0.9, 0.25]]
    arms_required: 1
    grasps: [[0, 0]]
    initial: [7.3, 5, 1.5708]
    goal: [12, 5, 0]
