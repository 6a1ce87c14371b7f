shapes: []
