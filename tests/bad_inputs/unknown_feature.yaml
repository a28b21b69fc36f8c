# Bad input: a feature name that does not exist.
servo:
  features: [xn, yn, moment_of_truth]
