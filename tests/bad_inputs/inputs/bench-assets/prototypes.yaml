prototypes: garbage
