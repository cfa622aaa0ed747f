"""``python -m estuarywaves``: the ``estuarywaves`` command line."""

import sys

from estuarywaves.cli.app import main

sys.exit(main())
