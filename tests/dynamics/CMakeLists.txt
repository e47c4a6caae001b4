# tests for dynamics (added by the issue that builds it)
