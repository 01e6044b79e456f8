"""The frontend: scene files (YAML) -> validated, immutable `model.Scene` objects.

`model` (Box, Scene), `compose` (YAML events -> located nodes, no constructor), `reader`
(located nodes -> values, every problem recorded), `load` (the scene's fields),
`generate` (seeded random scenes, and a scene back to YAML).
"""
