soil:
  prototypes: "abc
