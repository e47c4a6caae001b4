# tests for design (added by the issue that builds it)
