"""SpectralWatermark: robust spectral watermarks for triangle meshes.

The VTK classes of the SpectralWatermark::Filters module are available here directly, for
example ``from spectralwatermark import vtkWatermarkPatchFilter``; the functions read_mesh,
write_mesh, embed, extract, attack and distortion run the usual pipelines in one call.
"""

from .SpectralWatermarkFilters import *  # noqa: F401,F403
from .pipeline import (  # noqa: F401
    SpectralWatermarkError,
    attack,
    distortion,
    embed,
    extract,
    read_mesh,
    write_mesh,
)
