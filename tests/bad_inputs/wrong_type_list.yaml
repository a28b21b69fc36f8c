# Bad input: a scalar where a 3-vector is expected.
initial:
  translation_m: 0.1
