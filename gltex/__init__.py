"""gltex: headless GPU texturing of 3D models from calibrated photographs.

Stages (each a module with plain functions; the CLI and service are thin layers):
camera and scene model (`gltex.camera`, `gltex.mesh`, `gltex.facades`), file I/O
(`gltex.io`), the headless GL context (`gltex.gl`), and the sample scene generator
(`gltex.sample`).
"""

__version__ = "0.1.0"
