# Bad input: a PNG whose header says width 0.
texture: zero_width_texture.png
