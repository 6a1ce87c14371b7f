prototypes:
  - name: [
