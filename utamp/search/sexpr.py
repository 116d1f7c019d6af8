"""Tokenise PDDL text into nested lists that remember where each item started.

Every later error message names ``file:line:col``, so positions are kept on every node.
Names are case-insensitive in PDDL: symbols are lower-cased here, once.
"""

from __future__ import annotations

import bisect
import re

from ..errors import PDDLError


class _Located:
    """Remembers its offset in the text; line and column are worked out only when asked
    (for an error message), which keeps tokenising cheap."""

    __slots__ = ("pos", "_lines")

    @property
    def line(self) -> int:
        return bisect.bisect_right(self._lines, self.pos)

    @property
    def col(self) -> int:
        return self.pos - self._lines[self.line - 1] + 1


class Sym(_Located):
    """A symbol (name, variable, keyword or number), lower-cased."""

    __slots__ = ("text",)

    def __init__(self, text: str, pos: int, lines: list[int]):
        self.text, self.pos, self._lines = text, pos, lines

    def __repr__(self) -> str:
        return f"Sym({self.text!r}, {self.line}:{self.col})"


class Lst(_Located):
    """A parenthesised list."""

    __slots__ = ("items",)

    def __init__(self, items: tuple, pos: int, lines: list[int]):
        self.items, self.pos, self._lines = items, pos, lines

    def __len__(self) -> int:
        return len(self.items)

    def __getitem__(self, i):
        return self.items[i]

    def head(self) -> str | None:
        """The first item's text when it is a symbol (the list's keyword), else None."""
        if self.items and isinstance(self.items[0], Sym):
            return self.items[0].text
        return None


class FlatLst(Lst):
    """A list of plain symbols only (most of a large problem: its initial facts), read by
    one match: ``words`` holds their lower-cased texts; the located ``items`` are made only
    when something asks for them (a reader's slow path, an error message)."""

    __slots__ = ("words", "_text")

    def __init__(self, words: tuple[str, ...], pos: int, lines: list[int], text: str):
        self.words, self.pos, self._lines, self._text = words, pos, lines, text

    def __len__(self) -> int:
        return len(self.words)

    def __getattr__(self, name: str):
        # only an unset slot comes here: ``items``, made once from the text
        if name != "items":
            raise AttributeError(name)
        end = self._text.index(")", self.pos)
        self.items = tuple(Sym(m.group().lower(), m.start(), self._lines)
                           for m in _WORD.finditer(self._text, self.pos + 1, end))
        return self.items

    def head(self) -> str | None:
        return self.words[0] if self.words else None


Node = Sym | Lst


_BAD_CHAR = re.compile(r"[\x00-\x08\x0e-\x1f\x7f\ufffd]")
_COMMENT = re.compile(r";[^\n]*")
# a "?" always starts a token, as in FD's tokenizer: "(aircraft?a)" is "aircraft ?a"
_TOKEN = re.compile(r"\(([^()?;]*)\)|\(|\)|;[^\n]*|\??[^\s();?]+|\?")
_WORD = re.compile(r"[^\s()]+")


def parse_sexpr(text: str, path: str = "<string>") -> Lst:
    """Parse one top-level parenthesised expression; anything after it is an error."""
    lines = [0] + [m.end() for m in re.finditer("\n", text)]

    def where(offset: int) -> tuple[int, int]:
        line = bisect.bisect_right(lines, offset)
        return line, offset - lines[line - 1] + 1

    # comments may hold anything (FD skips them unread); blanked out, offsets kept
    bad = _BAD_CHAR.search(_COMMENT.sub(lambda m: " " * len(m.group()), text))
    if bad:
        raise PDDLError(f"not PDDL text: control or undecodable character {bad.group()!r} "
                        "(binary file?)", path, *where(bad.start()))
    stack: list[tuple[list, int]] = []
    top: Lst | None = None
    for m in _TOKEN.finditer(text):
        tok = m.group()
        c = tok[0]
        if c == ";":
            continue
        if top is not None:
            if tok == ")":
                raise PDDLError("unbalanced parentheses: ')' without a matching '('",
                                path, *where(m.start()))
            raise PDDLError("unexpected text after the end of the definition", path,
                            *where(m.start()))
        if c == "(" and m.group(1) is None:
            stack.append(([], m.start()))
            continue
        if c == "(":                                  # a flat list, read in one match
            node: Lst = FlatLst(tuple(m.group(1).lower().split()), m.start(), lines, text)
        elif c == ")":
            if not stack:
                raise PDDLError("unbalanced parentheses: ')' without a matching '('",
                                path, *where(m.start()))
            items, p0 = stack.pop()
            node = Lst(tuple(items), p0, lines)
        elif not stack:
            raise PDDLError(f"expected '(' but found {tok!r}", path, *where(m.start()))
        else:
            stack[-1][0].append(Sym(tok.lower(), m.start(), lines))
            continue
        if stack:
            stack[-1][0].append(node)
        else:
            top = node
    if stack:
        raise PDDLError("unbalanced parentheses: '(' is never closed", path,
                        *where(stack[-1][1]))
    if top is None:
        raise PDDLError("empty file: no PDDL definition found", path, 1, 1)
    return top
