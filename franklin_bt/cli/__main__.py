"""`python -m franklin_bt.cli`."""

import sys

from franklin_bt.cli import main

sys.exit(main())
