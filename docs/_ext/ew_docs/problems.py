"""The error a generator raises when the code does not say what its page must show."""

from __future__ import annotations

__all__ = ["DocumentationGap"]


class DocumentationGap(ValueError):
    """What a generated page cannot show, one line per problem.

    Parameters
    ----------
    page : str
        The page being generated (``"configuration"``, ``"file formats"``).
    problems : list of str
        One sentence each, naming the key, format or name and what is missing.
    """

    def __init__(self, page: str, problems: list[str]) -> None:
        self.page = page
        self.problems = list(problems)
        super().__init__(f"{page} page: " + "; ".join(self.problems))
