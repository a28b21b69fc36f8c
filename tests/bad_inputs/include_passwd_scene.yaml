# Bad input: a scene that includes a file outside the project that is not MJCF (/etc/passwd).
scene: include_passwd.xml
