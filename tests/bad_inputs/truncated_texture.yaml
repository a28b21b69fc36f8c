# Bad input: a PNG cut off after 120 bytes (valid signature and header, no image data).
texture: truncated_texture.png
