"""Tokenise PDDL text into nested lists that remember where each item started.

Every later error message names ``file:line:col``, so positions are kept on every node.
Names are case-insensitive in PDDL: symbols are lower-cased here, once.
"""

from __future__ import annotations

from dataclasses import dataclass

from .errors import PDDLError


@dataclass(frozen=True, slots=True)
class Sym:
    """A symbol (name, variable, keyword or number), lower-cased."""

    text: str
    line: int
    col: int


@dataclass(frozen=True, slots=True)
class Lst:
    """A parenthesised list; ``end_line`` is where its closing parenthesis stands."""

    items: tuple
    line: int
    col: int

    def __len__(self) -> int:
        return len(self.items)

    def __getitem__(self, i):
        return self.items[i]

    def head(self) -> str | None:
        """The first item's text when it is a symbol (the list's keyword), else None."""
        if self.items and isinstance(self.items[0], Sym):
            return self.items[0].text
        return None


Node = Sym | Lst


def _check_text(text: str, path: str) -> None:
    """Reject binary junk up front instead of reporting a confusing syntax error later."""
    for lineno, line in enumerate(text.split("\n"), start=1):
        for col, ch in enumerate(line, start=1):
            if ch in "\t\r\f\v":
                continue
            if ord(ch) < 32 or ord(ch) == 127 or ch == "\ufffd":
                raise PDDLError(
                    f"not PDDL text: control or undecodable character {ch!r} (binary file?)",
                    path, lineno, col)


def parse_sexpr(text: str, path: str = "<string>") -> Lst:
    """Parse one top-level parenthesised expression; anything after it is an error."""
    _check_text(text, path)
    stack: list[tuple[list, int, int]] = []
    top: Lst | None = None
    i, n = 0, len(text)
    line, col = 1, 1
    while i < n:
        ch = text[i]
        if ch == "\n":
            line += 1
            col = 1
            i += 1
            continue
        if ch.isspace():
            i += 1
            col += 1
            continue
        if ch == ";":
            while i < n and text[i] != "\n":
                i += 1
            continue
        if top is not None:
            if ch == ")":
                raise PDDLError("unbalanced parentheses: ')' without a matching '('",
                                path, line, col)
            raise PDDLError("unexpected text after the end of the definition", path, line, col)
        if ch == "(":
            stack.append(([], line, col))
            i += 1
            col += 1
            continue
        if ch == ")":
            if not stack:
                raise PDDLError("unbalanced parentheses: ')' without a matching '('",
                                path, line, col)
            items, l0, c0 = stack.pop()
            node = Lst(tuple(items), l0, c0)
            if stack:
                stack[-1][0].append(node)
            else:
                top = node
            i += 1
            col += 1
            continue
        start, c0 = i, col
        while i < n and not text[i].isspace() and text[i] not in "();":
            i += 1
        tok = text[start:i]
        col += i - start
        if not stack:
            raise PDDLError(f"expected '(' but found {tok!r}", path, line, c0)
        stack[-1][0].append(Sym(tok.lower(), line, c0))
    if stack:
        _, l0, c0 = stack[-1]
        raise PDDLError("unbalanced parentheses: '(' is never closed", path, l0, c0)
    if top is None:
        raise PDDLError("empty file: no PDDL definition found", path, 1, 1)
    return top
