extends: 5
