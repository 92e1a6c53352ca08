"""dropwall: SPH simulation of liquid drops hitting walls."""
__version__ = "0.1.0"
