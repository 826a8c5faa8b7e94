"""Evolving genomes: the Optimizer seam (optimizer.py), the paper's EA, and a run's folder."""
