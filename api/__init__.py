"""The HTTP service (installed as `a2ml_tamp.api`); built in the service issue."""
