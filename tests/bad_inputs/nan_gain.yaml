# Bad input: a NaN gain.
servo:
  gain: .nan
