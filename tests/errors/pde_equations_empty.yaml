name: p
pde:
  variables: [x, y]
  equations: []
