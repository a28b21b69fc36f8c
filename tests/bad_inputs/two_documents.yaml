# Bad input: a second YAML document after "---", which a reader of the first alone would drop
# with its negative gain and its misspelt key.
servo:
  moments: {gain: 0.5}
---
servo:
  moments: {gain: -5}
  gian: 1
