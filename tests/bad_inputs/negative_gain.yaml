# Bad input: a negative gain (lambda must be positive).
servo:
  moments:
    gain: -0.5
