prototypes: []
