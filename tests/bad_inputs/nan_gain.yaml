# Bad input: a NaN gain.
servo:
  moments:
    gain: .nan
