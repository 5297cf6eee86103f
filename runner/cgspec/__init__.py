"""cgspec: the runner, the vector validator, the oracles and the vector generators."""

__version__ = "0.1.0"
