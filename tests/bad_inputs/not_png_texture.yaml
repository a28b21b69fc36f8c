# Bad input: the texture is a text file with a .png name.
texture: not_a_png.png
