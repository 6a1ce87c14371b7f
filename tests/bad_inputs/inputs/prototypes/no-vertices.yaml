prototypes:
  - name: t
