# Bad input: a negative gain (lambda must be positive).
servo:
  gain: -0.5
