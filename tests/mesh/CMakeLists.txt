# (filled by the mesh tests)
