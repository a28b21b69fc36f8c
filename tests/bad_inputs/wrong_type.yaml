# Bad input: a string where an integer is expected.
camera:
  width: wide
