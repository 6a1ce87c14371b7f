prototypes: 3
