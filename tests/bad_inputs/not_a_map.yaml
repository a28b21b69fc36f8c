# Bad input: a scenario must be a map, not a list.
- camera
- servo
