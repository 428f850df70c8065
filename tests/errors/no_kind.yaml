name: t
parameters: {a: 1}
H: "a"
