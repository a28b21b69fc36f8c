# Bad input: the texture file does not exist.
texture: no_such_texture.png
