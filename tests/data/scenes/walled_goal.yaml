# The goal lies inside a closed box: no path exists at any resolution.
name: walled_goal
workspace: {min: [0, 0], max: [10, 8]}
obstacles:
  - name: box_left
    polygon: [[6, 2], [6.4, 2], [6.4, 6], [6, 6]]
  - name: box_right
    polygon: [[9, 2], [9.4, 2], [9.4, 6], [9, 6]]
  - name: box_bottom
    polygon: [[6, 1.6], [9.4, 1.6], [9.4, 2], [6, 2]]
  - name: box_top
    polygon: [[6, 6], [9.4, 6], [9.4, 6.4], [6, 6.4]]
  - name: divider
    polygon: [[3, 0], [3.4, 0], [3.4, 5], [3, 5]]
objects:
  - name: puck
    polygon: [[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]]
    arms_required: 1
    grasps: [[0, 0]]
    initial: [1.5, 1.5, 0]
    goal: [7.7, 4, 0]
