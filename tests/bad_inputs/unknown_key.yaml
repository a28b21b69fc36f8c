# Bad input: an unknown key (a typo of servo.moments.gain).
servo:
  moments:
    gian: 0.5
