# Bad input: a scene without the camera named 'camera'.
scene: no_camera.xml
