prototypes: &a [*a]
