"""Reconstruction engines: ``voxel`` (paper-faithful reference) and ``cgal``."""
