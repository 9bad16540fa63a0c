"""SOLT: point cloud resampling through a Series of Local Triangulations.

VTK-mode Python package (Debian's python3-vtk9). Example::

    import solt
    surface = solt.vtkSOLTSurface()
    surface.SetInputData(cloud)      # any vtkPointSet
    surface.Update()
"""
from .SOLTFilters import *  # noqa: F401,F403
