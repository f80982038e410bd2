# Malformed YAML: the 'arms_required' line is indented one column short of its mapping.
name: syntax_error
workspace: {min: [0, 0], max: [10, 10]}
objects:
  - name: box
    polygon: [[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]]
   arms_required: 1
    grasps: [[0, 0]]
    initial: [3, 5, 0]
