# Two arms, three objects (one needs both arms), five obstacles: the plan validator tests build
# plans for it by hand. The left arm moves cube_a, the right arm cube_b, then both carry the bar
# straight up between them.
name: plan_two_arms
workspace: {min: [0, 0], max: [20, 12]}

obstacles:
  - name: below_bar
    polygon: [[9.5, 0.5], [10.5, 0.5], [10.5, 1.5], [9.5, 1.5]]
  - name: above_bar
    polygon: [[9.5, 10.5], [10.5, 10.5], [10.5, 11.5], [9.5, 11.5]]
  - name: left_post
    polygon: [[0.5, 5.5], [1.0, 5.5], [1.0, 6.5], [0.5, 6.5]]
  - name: right_post
    polygon: [[19.0, 5.5], [19.5, 5.5], [19.5, 6.5], [19.0, 6.5]]
  - name: top_left_shelf
    polygon: [[4.0, 10.8], [6.0, 10.8], [6.0, 11.5], [4.0, 11.5]]

arms:
  - name: left
    base: [5, 6]
    links: [4, 4]
    link_width: 0.3
    rest: [-1.5708, 2.8, 0]
  - name: right
    base: [15, 6]
    links: [4, 4]
    link_width: 0.3
    rest: [1.5708, 2.8, 0]

objects:
  - name: cube_a
    polygon: [[-0.25, -0.25], [0.25, -0.25], [0.25, 0.25], [-0.25, 0.25]]
    arms_required: 1
    grasps: [[0, 0]]
    initial: [2, 9, 0]
    goal: [3, 3, 0]
  - name: cube_b
    polygon: [[-0.25, -0.25], [0.25, -0.25], [0.25, 0.25], [-0.25, 0.25]]
    arms_required: 1
    grasps: [[0, 0]]
    initial: [18, 3, 0]
    goal: [17, 9, 1.0]
  - name: bar
    polygon: [[-3.5, -0.3], [3.5, -0.3], [3.5, 0.3], [-3.5, 0.3]]
    arms_required: 2
    grasps: [[-2.5, 0], [2.5, 0]]
    initial: [10, 3, 0]
    goal: [10, 9, 0]
