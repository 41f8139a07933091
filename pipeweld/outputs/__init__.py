"""Writing outputs safely: locations checked first, files and folders swapped in whole.

The lowest layer above the exceptions: :mod:`~pipeweld.outputs.location` checks an output
path before the work starts, :mod:`~pipeweld.outputs.atomic` writes files and whole
folders atomically, :mod:`~pipeweld.outputs.text_formats` makes the JSON, YAML and CSV
texts (refusing NaN and infinities) and reads the CSVs back.
"""

__all__ = [
    "atomic",
    "location",
    "text_formats",
]
