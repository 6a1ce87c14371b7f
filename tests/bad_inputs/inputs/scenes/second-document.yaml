extends: /work/wt23/scenes/small-dig.yaml
---
seed: 3
