# The obstacle's polygon is a bow-tie: its edges [0] and [2] cross at (5.2, 1.2).
name: bow_tie
workspace: {min: [0, 0], max: [10, 10]}
obstacles:
  - name: tie
    polygon: [[4, 0], [6, 2], [6, 0], [4, 3]]
objects:
  - name: box
    polygon: [[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]]
    arms_required: 1
    grasps: [[0, 0]]
    initial: [2, 5, 0]
