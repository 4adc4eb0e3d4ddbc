"""``python -m excavator_fmu``: the same as the ``excavator-fmu`` command."""

import sys

from .cli import main

sys.exit(main())
