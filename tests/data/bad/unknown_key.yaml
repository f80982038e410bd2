# Valid YAML, but 'polgon' (line 6, column 5) is not a key of an object: did you mean 'polygon'?
name: unknown_key
workspace: {min: [0, 0], max: [10, 10]}
objects:
  - name: box
    polgon: [[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]]
    arms_required: 1
    grasps: [[0, 0]]
    initial: [3, 5, 0]
