"""Parse the A²ML notation (grammar: a2ml.lark, eq. 4) into primitives, segments, actions,
tasks and action constraints.

The lark grammar gives the shape of a text; the builder below gives it meaning and checks the
rules the grammar leaves generic: which parameters a primitive takes (eq. 3, see arguments.py),
that combined primitives stay in one space (eq. 4, lines 9-11), that a segment covers its space
(line 16). Every error is an InputError located at line and column: an A2mlSyntaxError (with
what was expected) when the text does not parse, an InputError when it parses but means nothing
valid. No lark exception leaves this module.
"""

from __future__ import annotations

import functools
import re
from collections.abc import Iterator
from importlib import resources
from pathlib import Path
from typing import Literal, cast, get_args, overload

from lark import Lark, Token, Tree
from lark.exceptions import LarkError, UnexpectedCharacters, UnexpectedInput, UnexpectedToken
from lark.parsers.lalr_parser_state import ParserState

from a2ml_tamp.errors import A2mlSyntaxError, InputError, Location
from a2ml_tamp.language.arguments import Arg, Group, Reader, bind, located, size, with_size
from a2ml_tamp.language.constraints import GoalConstraint, PathConstraint, Strength
from a2ml_tamp.language.expressions import Name
from a2ml_tamp.language.primitives import Primitive, complement
from a2ml_tamp.language.structure import Action, Segment, Task
from a2ml_tamp.language.variables import (
    Kind,
    Space,
    StateVariable,
    complete_variables,
    variables_from_text,
)

Start = Literal[
    "auto", "primitive", "segment", "action", "task", "goal_constraint", "path_constraint"
]
Parsed = Primitive | Segment | Action | Task | GoalConstraint | PathConstraint
_STARTS: tuple[str, ...] = get_args(Start)


_CONNECTORS = frozenset({"PA", "MINUS_PA", "TR", "SE", "PRIORITY"})
_GOES_ON = frozenset({"=", ":=", ",", "+", "-", "*", "/", "."})
_OPEN, _CLOSE = frozenset("([{"), frozenset(")]}")


class _Lines:
    """Turns the ends of statements into _SEP tokens: a ';', or a newline outside brackets
    that neither follows a token asking for more (a connector, an operator, '=', ',') nor
    comes before a line that starts with a connector ('  +Tr MS2')."""

    always_accept = ("_NL", "SEMICOLON")

    def process(self, stream: Iterator[Token]) -> Iterator[Token]:
        depth = 0
        previous: Token | None = None
        pending: Token | None = None  # a newline or ';' that may end a statement
        for token in stream:
            if token.type in ("_NL", "SEMICOLON"):
                ends = token.type == "SEMICOLON" or (
                    depth == 0
                    and previous is not None
                    and previous.type not in _CONNECTORS
                    and str(previous) not in _GOES_ON
                )
                if ends and previous is not None and (pending is None or token.type == "SEMICOLON"):
                    pending = token
                continue
            if pending is not None:
                if pending.type == "SEMICOLON" or token.type not in _CONNECTORS:
                    yield Token.new_borrow_pos("_SEP", ";", pending)
                pending = None
            depth += (str(token) in _OPEN) - (str(token) in _CLOSE)
            previous = token
            yield token
        if pending is not None:
            yield Token.new_borrow_pos("_SEP", ";", pending)


@functools.cache
def _grammar() -> Lark:
    text = resources.files(__package__).joinpath("a2ml.lark").read_text(encoding="utf-8")
    return Lark(
        text,
        parser="lalr",
        lexer="basic",
        postlex=_Lines(),
        propagate_positions=True,
        maybe_placeholders=False,
    )


@overload
def parse(text: str, source: str = ..., *, start: Literal["primitive"]) -> Primitive: ...
@overload
def parse(text: str, source: str = ..., *, start: Literal["segment"]) -> Segment: ...
@overload
def parse(text: str, source: str = ..., *, start: Literal["action"]) -> Action: ...
@overload
def parse(text: str, source: str = ..., *, start: Literal["task"]) -> Task: ...
@overload
def parse(text: str, source: str = ..., *, start: Literal["goal_constraint"]) -> GoalConstraint: ...
@overload
def parse(text: str, source: str = ..., *, start: Literal["path_constraint"]) -> PathConstraint: ...
@overload
def parse(text: str, source: str = ..., start: Start = ...) -> Parsed: ...
def parse(text: str, source: str = "<text>", start: Start = "auto") -> Parsed:
    """The structure `text` writes in the A²ML notation; `source` names it in errors.

    start: what the text must be. 'auto' gives the simplest structure the text denotes: one
    term is a Primitive; terms joined by +Pa that cover a space are a Segment (else one
    Primitive, eq. 4 line 9); with +Tr an Action; with +Se a Task; in braces a goal or path
    constraint. 'segment', 'action' and 'task' also take a smaller structure and wrap it;
    'primitive' merges a segment into its complete primitive. A text of definitions
    (`MS1 = ...`) has the value of its last statement.
    """
    if start not in _STARTS:
        raise InputError(f"unknown start {start!r}; valid: {', '.join(_STARTS)}")
    try:
        tree = _grammar().parse(text)
    except UnexpectedInput as error:
        raise _syntax_error(error, text, source) from None
    except LarkError as error:
        raise A2mlSyntaxError(str(error), Location(source, 1, 1)) from None
    try:
        return _Builder(source).document(tree, start, text)
    except RecursionError:
        raise InputError("the text is nested too deeply", Location(source)) from None


def parse_file(path: str | Path, start: Start = "auto") -> Parsed:
    """Parse the UTF-8 file at `path`; errors are located in it."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as error:
        raise InputError(f"cannot read the file: {error.strerror}", Location(str(path))) from None
    except UnicodeDecodeError as error:
        message = f"the file is not UTF-8 text ({error.reason})"
        raise InputError(message, Location(str(path))) from None
    return parse(text, source=str(path), start=start)


# ---- syntax errors -----------------------------------------------------------------------------

_TERMINAL_WORDS = {
    "HEAD": "a primitive such as Pw^g",
    "NAME": "a name",
    "QUOTED": "a quoted name",
    "PARAM": "a parameter such as ?box",
    "NUMBER": "a number",
    "PA": "'+Pa'",
    "MINUS_PA": "'-Pa'",
    "TR": "'+Tr'",
    "SE": "'+Se'",
    "KIND": "'^g' or '^p'",
    "PRIORITY": "'//'",
    "_SEP": "';' or a new line",
    "$END": "the end of the text",
}


def _words(terminals: set[str] | frozenset[str] | list[str]) -> tuple[str, ...]:
    """Human words for lark's terminal names: "'+Pa'", "a number", "')'"."""
    patterns = {t.name: t.pattern for t in _grammar().terminals}
    words = set()
    for name in terminals:
        if name in _TERMINAL_WORDS:
            words.add(_TERMINAL_WORDS[name])
        elif name in patterns and patterns[name].type == "str":
            words.add(f"'{patterns[name].value}'")
        else:
            words.add(name)
    return tuple(sorted(words, key=lambda w: (not w.startswith("'"), w)))


def _acceptable(state: object, candidates: set[str]) -> set[str]:
    """The terminals the LALR parser in `state` would really shift (the lexer's own list also
    holds the look-aheads of merged states)."""
    if not isinstance(state, ParserState):
        return candidates
    accepted = set()
    for name in (*candidates, "$END"):
        trial = state.copy()
        try:
            trial.feed_token(Token(name, ""), name == "$END")
        except UnexpectedToken:
            continue
        accepted.add(name)
    return accepted


def _end_of(text: str) -> tuple[int, int]:
    return text.count("\n") + 1, len(text) - text.rfind("\n")


def _syntax_error(error: UnexpectedInput, text: str, source: str) -> A2mlSyntaxError:
    if isinstance(error, UnexpectedToken) and error.token.type != "$END":
        token = error.token
        kind = {"HEAD": "primitive ", "NAME": "name ", "NUMBER": "number "}.get(token.type, "")
        return A2mlSyntaxError(
            f"unexpected {kind}{str(token)!r}",
            Location(source, token.line, token.column),
            _words(error.accepts or error.expected),
        )
    if isinstance(error, UnexpectedCharacters):
        return A2mlSyntaxError(
            f"unexpected character {error.char!r}",
            Location(source, error.line, error.column),
            _words(_acceptable(error.state, error.allowed or set())),
        )
    line, column = _end_of(text)
    expected = getattr(error, "accepts", None) or getattr(error, "expected", None) or set()
    return A2mlSyntaxError(
        "unexpected end of text", Location(source, line, column), _words(expected)
    )


# ---- the builder -------------------------------------------------------------------------------


class _Void:
    """'void' alone: no goal or no path; which of the two, the start (or the braces) says."""


_VOID = _Void()
_KIND_SUFFIX = re.compile(r"(?:\^\{?\s*(-?)\s*([gp])\s*\}?|(⁻?)([ᵍᵖ]))$")
_SUPERSCRIPTS = {"ᵍ": "g", "ᵖ": "p"}


def _kind(text: str) -> tuple[int, bool, Kind]:
    """Where a head's kind begins, whether it is a complement (^-g), and the kind."""
    match = _KIND_SUFFIX.search(text)
    assert match is not None  # the lexer matched KIND
    negated = bool(match.group(1) or match.group(3))
    return match.start(), negated, Kind(match.group(2) or _SUPERSCRIPTS[match.group(4)])


def _space_of(variables: tuple[StateVariable, ...]) -> Space | None:
    """The space whose complete primitive (eq. 4, lines 12-13) `variables` are, if any."""
    for space in Space:
        if len(variables) == 3 and set(variables) == set(complete_variables(space)):
            return space
    return None


class _Term:
    """A primitive in a +Pa chain; `complements` is the MP it says it complements (Os^-g)."""

    def __init__(
        self,
        primitive: Primitive,
        complements: tuple[StateVariable, ...] | None,
        location: Location,
    ) -> None:
        self.primitive, self.complements, self.location = primitive, complements, location


class _Builder:
    """Turns a parse tree into the language's values, rule by rule, with located errors."""

    def __init__(self, source: str) -> None:
        self.source = source
        self.reader = Reader(source)
        self.definitions: dict[str, tuple[object, Location]] = {}

    def at(self, node: Tree | Token) -> Location:
        return self.reader.at(node)

    # -- statements (eq. 12: MS1 = ...; A_VII = MS1 +Tr MS2 +Tr MS3)

    def document(self, tree: Tree, start: Start, text: str) -> Parsed:
        value: object = None
        location = Location(self.source, 1, 1)
        for index, child in enumerate(tree.children):
            location = self.at(child)
            if child.data == "definition":
                value = self.define(*child.children)
            elif index < len(tree.children) - 1:
                message = "only the last statement may be unnamed: name this one (X = ...)"
                raise InputError(message, location)
            else:
                value = self.body(child)
        if value is None:
            line, column = _end_of(text)
            empty = Location(self.source, line, column)
            raise A2mlSyntaxError("the text is empty", empty, _words({"HEAD", "NAME"}))
        return self.coerce(value, start, location)

    def define(self, token: Token, body: Tree) -> object:
        name = str(token)
        if name in self.definitions:
            first = self.definitions[name][1]
            message = f"{name} is defined twice (first at line {first.line})"
            raise InputError(message, self.at(token))
        if name == "void" or variables_from_text(name) is not None:
            raise InputError(f"{name} is a word of the notation, not a free name", self.at(token))
        value = self.body(body)
        self.definitions[name] = (value, self.at(token))
        return value

    def body(self, tree: Tree) -> object:
        return self.constraint(tree) if tree.data == "constraint" else self.task(tree)

    # -- line 18: T := A {+Se A}

    def task(self, tree: Tree) -> object:
        children = [c for c in tree.children if isinstance(c, Tree)]
        parts = [self.action(c) for c in children]
        if len(parts) == 1:
            return parts[0]
        actions: list[Action] = []
        for part, child in zip(parts, children, strict=True):
            if isinstance(part, Task):
                actions.extend(part.actions)
            else:
                actions.append(self.coerce(part, "action", self.at(child)))
        return Task(tuple(actions))

    # -- line 17: A := MS {+Tr MS}

    def action(self, tree: Tree) -> object:
        if len(tree.children) == 1:
            return self.segment(tree.children[0])
        segments: list[Segment] = []
        overlaps: list[float | None] = []
        for child in tree.children:
            if isinstance(child, Token):  # +Tr or +Tr(overlap)
                overlaps.append(self.overlap(child))
                continue
            part = self.segment(child)
            if isinstance(part, Action):  # a named action: its segments and overlaps
                segments.extend(part.segments)
                overlaps.extend(part.overlaps)
            else:
                segments.append(self.coerce(part, "segment", self.at(child)))
        return located(self.at(tree), lambda: Action(tuple(segments), tuple(overlaps)))

    def overlap(self, token: Token) -> float | None:
        match = re.search(r"\(\s*([^)\s]+)\s*\)", str(token))
        if match is None:
            return None
        try:
            value = float(match.group(1))
        except ValueError:
            raise InputError(
                f"the overlap {match.group(1)!r} is not a number", self.at(token)
            ) from None
        return value

    # -- line 16: MS := MP +Pa MP^-   (lines 9-11: MP := MPB {+Pa MPB})

    def segment(self, tree: Tree) -> object:
        children = [c for c in tree.children if isinstance(c, Tree)]
        items = [self.term(c) for c in children]
        location = self.at(tree)
        if len(items) == 1:
            item = items[0]
            return item.primitive if isinstance(item, _Term) else item
        terms = [self.as_term(item, child) for item, child in zip(items, children, strict=True)]
        for term in terms[:-1]:
            if term.complements is not None:
                message = "a complement MP^- comes last: MS = MP +Pa MP^- (eq. 4, line 16)"
                raise InputError(message, term.location)
        last = terms[-1]
        if last.complements is not None:
            mp = self.combine(terms[:-1], location)
            if set(mp.variables) != set(last.complements):
                said = " ".join(v.symbol for v in last.complements)
                got = " ".join(v.symbol for v in mp.variables)
                message = f"the complement of {said} follows {got}: MP^- must complement MP"
                raise InputError(f"{message} (eq. 4, line 16)", last.location)
            return located(location, lambda: Segment(mp, last.primitive))
        if _space_of(tuple(v for term in terms for v in term.primitive.variables)) is not None:
            first, rest = terms[0].primitive, self.combine(terms[1:], location)
            return located(location, lambda: Segment(first, rest))
        return self.combine(terms, location)

    def as_term(self, item: object, tree: Tree) -> _Term:
        if isinstance(item, _Term):
            return item
        what = "'void'" if item is _VOID else f"a {type(item).__name__.lower()}"
        raise InputError(f"{what} cannot be combined with +Pa; +Pa joins primitives", self.at(tree))

    @staticmethod
    def combine(terms: list[_Term], location: Location) -> Primitive:
        basics = tuple(b for term in terms for b in term.primitive.basics)
        return located(location, lambda: Primitive(basics))

    def term(self, tree: Tree) -> object:
        if tree.data == "primitive":
            return self.primitive(tree)
        if tree.data == "group":
            terms = [self.as_term(self.term(c), c) for c in tree.children if isinstance(c, Tree)]
            return _Term(self.combine(terms, self.at(tree)), None, self.at(tree))
        if tree.data == "explicit_complement":
            return self.explicit_complement(tree)
        name = tree.children[0]
        assert isinstance(name, Token)  # the grammar's reference is one NAME token
        return self.reference(name)

    def reference(self, token: Token) -> object:
        name = str(token).strip("'")
        if name == "void":
            return _VOID
        if name not in self.definitions:
            known = ", ".join(self.definitions) or "none yet"
            raise InputError(f"{name} is not defined (defined: {known})", self.at(token))
        value = self.definitions[name][0]
        return _Term(value, None, self.at(token)) if isinstance(value, Primitive) else value

    # -- lines 1-13: a head (variables and kind) and its parameters (eq. 3)

    def primitive(self, tree: Tree) -> _Term:
        head = tree.children[0]
        location = self.at(head)
        end, negated, kind = _kind(str(head))
        variables = variables_from_text(str(head)[:end])
        assert variables is not None  # the lexer matched the variables
        space: Space | None = None
        arguments: Tree | None = None
        for child in tree.children[1:]:
            if child.data == "space":
                token = child.children[0]
                assert isinstance(token, Token)  # the grammar's space is one token
                space = self.space(token)
            else:
                arguments = child
        complements: tuple[StateVariable, ...] | None = None
        targets = variables
        if negated:  # eq. 12's shorthand: Os^-g is the rest of Os's space, goal-directed
            targets = located(location, lambda: complement(variables, space))
            complements = variables
            if not targets:
                names = " ".join(v.symbol for v in variables)
                raise InputError(f"{names} is complete: its complement is empty", location)
        elif space is not None:
            raise InputError(
                "a space [CPSA] or [HAT] only says whose complement Ow^-g is", location
            )
        basics = bind(self.arguments(arguments, location), targets, kind, str(head), location)
        return _Term(located(location, lambda: Primitive(basics)), complements, location)

    def arguments(self, tree: Tree | None, location: Location) -> Group:
        if tree is None:
            return Group((), (), False, location)
        return self.reader.group(tree, braces=False)

    def space(self, token: Token) -> Space:
        for space in Space:
            if str(token) == space.value:
                return space
        raise InputError(f"unknown space {str(token)!r}; valid: CPSA, HAT", self.at(token))

    def explicit_complement(self, tree: Tree) -> _Term:
        """(O_wP_wθ_sw -Pa MP^C)^k(...) of eq. 4, lines 14-15."""
        location = self.at(tree)
        sides: tuple[list[StateVariable], list[StateVariable]] = ([], [])
        side = 0
        arguments: Tree | None = None
        kind_token = ""
        for child in tree.children:
            if isinstance(child, Tree):
                arguments = child
            elif child.type == "MINUS_PA":
                side = 1
            elif child.type == "KIND":
                kind_token = str(child)
            else:
                found = variables_from_text(str(child))
                if found is None:
                    raise InputError(f"{str(child)!r} is not a state variable", self.at(child))
                sides[side].extend(found)
        whole, removed = tuple(sides[0]), tuple(sides[1])
        if _space_of(whole) is None:
            message = "before -Pa comes a complete primitive, Ow Pw theta_sw or Os theta_e Ow"
            raise InputError(f"{message} (eq. 4, lines 12-13)", location)
        if not set(removed) < set(whole):
            parts = " ".join(v.symbol for v in whole)
            raise InputError(f"after -Pa comes a part of {parts}", location)
        _, negated, kind = _kind(kind_token)
        if negated:
            raise InputError("(... -Pa ...) is already a complement: write ^g or ^p", location)
        targets = tuple(v for v in whole if v not in removed)
        basics = bind(self.arguments(arguments, location), targets, kind, "MP^-", location)
        return _Term(located(location, lambda: Primitive(basics)), removed, location)

    # -- sec. 5.1-5.2: GC(A) = void | {G} | {G1 // G2};  PC(A) = void | {P, S} | {P, hard|soft}

    def constraint(self, tree: Tree) -> object:
        location = self.at(tree)
        parts: list[object] = []
        priority = False
        extra = None
        for child in tree.children:
            if isinstance(child, Token) and child.type == "PRIORITY":
                priority = True
            elif isinstance(child, Tree) and child.data == "segment":
                parts.append(self.segment(child))
            else:
                extra = self.reader.value(child), self.at(child)
        if parts == [_VOID] and extra is None:
            return _VOID
        goals = [self.merged(part, location) for part in parts]
        if priority:
            if extra is not None:
                raise InputError("{G1 // G2} takes nothing after the goals", extra[1])
            return located(location, lambda: GoalConstraint(goals[0], goals[1]))
        primitive = goals[0]
        if extra is None:
            if primitive.kind is Kind.GOAL:
                return GoalConstraint(primitive)
            return located(location, lambda: PathConstraint(primitive))
        value, where = extra
        if isinstance(value, Name) and value.name in ("hard", "soft"):
            strength = Strength(value.name)
            return located(location, lambda: PathConstraint(primitive, strength))
        if primitive.kind is not Kind.PATH:
            raise InputError("{P, S} is a path constraint: P must be path-constrained", where)
        sized = with_size(primitive.basics, size(Arg(value, where)))
        if sized is None:
            raise InputError("{P, S}: every moving part of P already has its S", where)
        return located(location, lambda: PathConstraint(Primitive(sized)))

    @staticmethod
    def merged(part: object, location: Location) -> Primitive:
        """A constraint's primitive; a segment written in braces is its complete primitive."""
        if isinstance(part, Segment):
            rest = part.complement.basics if part.complement else ()
            return Primitive(part.primitive.basics + rest)
        if isinstance(part, Primitive):
            return part
        raise InputError("a constraint holds a primitive: {G}, {G1 // G2} or {P, hard}", location)

    # -- what the caller asked for

    @overload
    def coerce(self, value: object, start: Literal["segment"], location: Location) -> Segment: ...
    @overload
    def coerce(self, value: object, start: Literal["action"], location: Location) -> Action: ...
    @overload
    def coerce(self, value: object, start: Start, location: Location) -> Parsed: ...
    def coerce(self, value: object, start: Start, location: Location) -> Parsed:
        """`value` as the structure `start` names, wrapping a smaller structure if it can."""
        if start in ("goal_constraint", "path_constraint"):
            wanted = GoalConstraint if start == "goal_constraint" else PathConstraint
            if value is _VOID:
                return wanted()
            if isinstance(value, wanted):
                return value
        elif value is _VOID:
            message = "'void' alone may be a goal or a path constraint: parse it with a start"
            raise InputError(message, location)
        elif start == "auto":
            return cast(Parsed, value)
        elif start == "primitive" and isinstance(value, (Primitive, Segment)):
            return self.merged(value, location)
        elif start == "segment":
            if isinstance(value, Primitive):
                return located(location, lambda: Segment(value))
            if isinstance(value, Action) and len(value.segments) == 1:
                return value.segments[0]
            if isinstance(value, Segment):
                return value
        elif start == "action":
            if isinstance(value, Task) and len(value.actions) == 1:
                return value.actions[0]
            if isinstance(value, Action):
                return value
            if isinstance(value, (Primitive, Segment)):
                return Action((self.coerce(value, "segment", location),))
        elif start == "task":
            if isinstance(value, Task):
                return value
            if isinstance(value, (Primitive, Segment, Action)):
                return Task((self.coerce(value, "action", location),))
        article = "an" if start == "action" else "a"
        message = f"expected {article} {start.replace('_', ' ')}, got a {type(value).__name__}"
        raise InputError(message, location)
