# Bad input: a second YAML document after "---", which a reader of the first alone would drop
# with its negative gain and its misspelt key.
servo:
  gain: 0.5
---
servo:
  gain: -5
  gian: 1
