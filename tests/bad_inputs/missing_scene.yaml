# Bad input: the MJCF scene file does not exist.
scene: no_such_scene.xml
