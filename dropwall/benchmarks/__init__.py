"""The benchmarks of ``dropwall bench NAME`` (dropwall/bench.py), one module each; benchmarks/README.md
in the repository has their definitions and the committed results."""
