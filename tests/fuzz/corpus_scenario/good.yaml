# A valid scenario, for the cases whose fault lies elsewhere (output folder, --set, CLI).
camera:
  width: 80
  height: 60
servo:
  max_iterations: 2
