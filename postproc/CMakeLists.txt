# postproc: see the issue that builds this module.
