"""Markdown helpers shared by the report.md sections."""

from __future__ import annotations


def split_section(markdown: str) -> tuple[str, str]:
    """Split a ``## Heading`` section into (heading, body), as the weld job assembles them.

    Args:
        markdown: a section that starts with a level-2 heading and a blank line.

    Returns:
        The heading without ``## `` and the body without surrounding blank lines.
    """
    head, _, body = markdown.partition("\n\n")
    return head.removeprefix("## "), body.strip()
