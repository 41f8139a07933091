"""``python -m pipeweld``: the same command line as the ``pipeweld`` script."""

import sys

from pipeweld.cli import main

if __name__ == "__main__":
    sys.exit(main())
