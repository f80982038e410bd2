# A 5 x 1 bar must pass a wall 4 thick through a horizontal slot 1.3 high: it fits only lying
# flat, within about two degrees of theta = 0, and starts and ends standing upright. No cell
# centre of pf's default grid fits the slot, so pf must refine to find the path (and must never
# call it infeasible).
name: slot
workspace: {min: [0, 0], max: [24, 12]}
obstacles:
  - name: wall_below
    polygon: [[10, 0], [14, 0], [14, 5.35], [10, 5.35]]
  - name: wall_above
    polygon: [[10, 6.65], [14, 6.65], [14, 12], [10, 12]]
objects:
  - name: bar
    polygon: [[-2.5, -0.5], [2.5, -0.5], [2.5, 0.5], [-2.5, 0.5]]
    arms_required: 1
    grasps: [[0, 0]]
    initial: [4, 6, 1.5708]
    goal: [20, 6, 1.5708]
