"""``python -m pipeweld``: the same command line as the ``pipeweld`` script."""

from pipeweld.cli import run

if __name__ == "__main__":
    run()
