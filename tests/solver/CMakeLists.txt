# tests for solver (added by the issue that builds it)
