"""The backend: scene -> formula -> SMT-LIB2 text.

`formula` (the one node representation), `zones` (the clearance zones formula (5) needs),
`encode` (formulas (1)-(6)), `sexpr` (reading SMT-LIB text back), `printer` (text built
directly, streamed), `check` (the emitted text held to its logic), `compile` (to a file
or a stream).
"""
