# Bad input: a zero image width.
camera:
  width: 0
  height: 240
