pile: {height_m: 0.1
