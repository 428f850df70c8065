name: p
pde:
  variables: [x, y]
  equations:
    - 5
