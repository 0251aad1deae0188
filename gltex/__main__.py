"""``python -m gltex`` runs the command line."""

import sys

from gltex.cli import main

sys.exit(main())
