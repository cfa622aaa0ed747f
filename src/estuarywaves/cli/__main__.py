"""``python -m estuarywaves.cli``: the command line."""

import sys

from estuarywaves.cli.app import main

sys.exit(main())
