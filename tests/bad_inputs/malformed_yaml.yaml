# Bad input: malformed YAML (an unclosed flow map).
camera: {width: 320, height: 240
servo:
  moments: {gain: 0.5}
