# Bad input: an unknown key (a typo of servo.gain).
servo:
  gian: 0.5
