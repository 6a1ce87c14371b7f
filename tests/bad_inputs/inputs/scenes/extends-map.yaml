extends: {a: 1}
