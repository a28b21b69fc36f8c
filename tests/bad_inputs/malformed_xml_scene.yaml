# Bad input: an MJCF that is not well-formed XML.
scene: malformed.xml
