name: t
states: [x1, x2]
  H: "x1"
