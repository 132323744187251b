"""``python -m crashsim_fmpy``: the command ``crashsim-fmpy`` (the study on the fmpy master)."""

import sys

from .study import main

sys.exit(main())
