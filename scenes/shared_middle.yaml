# Two arms whose paths meet over the middle. ARM_2 places its block at the left of the middle,
# reaching across; ARM_1 then places its block right where ARM_2's links passed. Starting ARM_1's
# path too early would make the arms collide, so the parallelizer overlaps the two paths only in
# part: ARM_1 sets out while ARM_2 is still withdrawing.
name: shared_middle
workspace: {min: [0, 0], max: [16, 10]}
obstacles:
  - name: post
    polygon: [[7.5, 8.6], [8.5, 8.6], [8.5, 10], [7.5, 10]]
arms:
  - name: ARM_1
    base: [1, 4.5]
    links: [5, 4.5]
    link_width: 0.4
    rest: [1.5708, 2.8, 0]
  - name: ARM_2
    base: [15, 4.5]
    links: [5, 4.5]
    link_width: 0.4
    rest: [1.5708, -2.8, 0]
objects:
  - name: LEFT
    polygon: [[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]]
    arms_required: 1
    grasps: [[0, 0]]
    initial: [1.5, 2, 0]
    goal: [8, 3.3, 0]
  - name: RIGHT
    polygon: [[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]]
    arms_required: 1
    grasps: [[0, 0]]
    initial: [14.5, 2, 0]
    goal: [6, 3.3, 0]
