pile_height_m: [
