"""The Numba SPH core: kernels, equations of state, neighbour search, pair terms, walls, integrator."""
