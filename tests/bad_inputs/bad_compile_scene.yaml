# Bad input: an MJCF that is well-formed XML but fails MuJoCo's compiler.
scene: bad_compile.xml
