"""`python -m franklin_bt.cli`."""

import sys

from franklin_bt.cli.command_line import main

sys.exit(main())
