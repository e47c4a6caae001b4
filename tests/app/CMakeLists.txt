# tests for app (added by the issue that builds it)
