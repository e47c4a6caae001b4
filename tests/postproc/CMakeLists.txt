# tests for postproc (added by the issue that builds it)
