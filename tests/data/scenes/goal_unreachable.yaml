# One arm of reach 6 at the lower-left corner; the box's goal at the upper-right corner is about
# 10.6 away from its base, so no arm reaches its grasp point there.
name: goal_unreachable
workspace: {min: [0, 0], max: [10, 10]}

arms:
  - name: arm
    base: [1, 1]
    links: [3, 3]
    link_width: 0.2
    rest: [0.7854, 2.8, 0]

objects:
  - name: box
    polygon: [[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]]
    arms_required: 1
    grasps: [[0, 0]]
    initial: [3, 3, 0]
    goal: [8.5, 8.5, 0]
