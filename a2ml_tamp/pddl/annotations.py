"""GC(A) and PC(A) of PDDL actions in A²ML notation, written in `;;` comments inside each action.

Why comments inside the action, not a sidecar file: a stock PDDL planner reads the domain
unchanged (comments are PDDL's own), the geometry of an action stays beside its symbolic
preconditions and effects where a reader looks for it, and one file is the whole domain — the
file `GET /domains/{name}` serves and a user edits. PDDL parsers drop comments, so this module
finds them itself: it locates the `(:action NAME` headers and their closing parentheses in the
text (that is locating, not parsing; all PDDL parsing is unified-planning's PDDLReader's) and
reads the `;;` lines between.

Syntax. A full line whose comment starts with `;;` and then `@key` gives a key; the next `;;`
lines without a key continue it (a blank line, a code line, a `;` or `;;;` comment or an empty
`;;` ends it). Names are written in lower case, as unified-planning reads PDDL.

    ;; @gc <goal constraint>   void | {G} | {G1 // G2}                        (sec. 5.1-5.2)
    ;; @pc <path constraint>   void | {P, S} | {P, hard} | {P, soft}
    ;; @carries ?x ...         moves rigidly with the hand (held or pushed), ends where left
    ;; @grasps ?x ...          held from the end of the action
    ;; @releases ?x ...        let go at the end; stays where it is
    ;; @removes ?x ...         gone from the scene after the action (dropped into a bin)
    ;; @backend qp|rrt|auto    the segment solver this action must use (default auto)
    ;; @on-failure <cause> => <atom> ...   facts the domain declares for a failure cause

GC and PC are parsed by the language layer (`a2ml_tamp.language.parse`, starts
goal_constraint / path_constraint) and kept ungrounded: values may be `?b` parameters, scene
names (`home`, `box_a.position`), calls (`position(?b)`) and arithmetic; grounding gives them
numbers. A missing @gc or @pc is void. The pair must make one of the seven action types of
fig. 3; `ActionAnnotation.action_type` says which. Causes: `collision(?v)` (the motion was
blocked by the scene object bound to the new variable ?v), `unreachable` (no IK, out of reach),
`limits` (joint limits), `any` (whatever the cause, added to the specific rule). Atoms are
positive, over the action's parameters, the cause's variable and the domain's constants:
`;; @on-failure collision(?other) => (obstructs ?other ?b)`.

Every error is an InputError at the file, line and column, its field naming the action.
Actions without annotations are purely symbolic.
"""

from __future__ import annotations

import re
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass, field, fields, is_dataclass
from typing import TYPE_CHECKING, Literal, cast, get_args

from a2ml_tamp.errors import (
    A2mlError,
    A2mlSyntaxError,
    InputError,
    LanguageRuleError,
    Location,
    UnknownNameError,
)
from a2ml_tamp.language import GoalConstraint, PathConstraint, parse
from a2ml_tamp.language.expressions import Parameter
from a2ml_tamp.motion.action_types import ActionType, classify
from a2ml_tamp.motion.solver_names import BACKENDS, Backend
from a2ml_tamp.pddl.atoms import Atom
from a2ml_tamp.status import FeedbackCause

if TYPE_CHECKING:
    from unified_planning.model import Problem

Role = Literal["carries", "grasps", "releases", "removes"]
CAUSES: tuple[str, ...] = tuple(FeedbackCause)
ROLES: tuple[str, ...] = get_args(Role)
KEYS: tuple[str, ...] = ("gc", "pc", *ROLES, "backend", "on-failure")


@dataclass(frozen=True)
class FactPattern:
    """A positive atom of an @on-failure rule; args are '?var' variables or constant names."""

    predicate: str
    args: tuple[str, ...]

    def __str__(self) -> str:
        return "(" + " ".join((self.predicate, *self.args)) + ")"

    def ground(self, binding: Mapping[str, str]) -> Atom:
        """The atom with each '?var' replaced by binding['var']."""
        return Atom(self.predicate, tuple(_bound(a, binding) for a in self.args))


@dataclass(frozen=True)
class FailureRule:
    """`@on-failure cause(?variable) => facts`: what the domain declares for a failure."""

    cause: FeedbackCause
    variable: str | None  # the cause's variable, without '?' (collision only)
    facts: tuple[FactPattern, ...]
    location: Location = field(default_factory=Location, compare=False)


@dataclass(frozen=True)
class ActionAnnotation:
    """The geometry of one PDDL action: its GC and PC (ungrounded), action type (I-VII),
    the objects it moves, grasps, releases or removes, its backend and its failure facts."""

    action: str
    parameters: tuple[str, ...]  # the action's parameter names, without '?'
    gc: GoalConstraint
    pc: PathConstraint
    action_type: ActionType  # a StrEnum: == "IV" holds
    gc_text: str = "void"
    pc_text: str = "void"
    carries: tuple[str, ...] = ()  # '?param' or constant names, as written
    grasps: tuple[str, ...] = ()
    releases: tuple[str, ...] = ()
    removes: tuple[str, ...] = ()
    backend: Backend = "auto"
    on_failure: tuple[FailureRule, ...] = ()
    location: Location = field(default_factory=Location, compare=False)

    def bind(self, args: Sequence[str]) -> dict[str, str]:
        """Parameter name (without '?') -> object, for the grounded action `args`."""
        if len(args) != len(self.parameters):
            raise A2mlError(
                f"{self.action} takes {len(self.parameters)} arguments, got {len(args)}"
            )
        return dict(zip(self.parameters, (a.lower() for a in args), strict=True))

    def objects(self, role: Role, args: Sequence[str]) -> tuple[str, ...]:
        """The objects the grounded action carries / grasps / releases / removes."""
        if role not in ROLES:
            raise UnknownNameError("role", role, ROLES)
        binding = self.bind(args)
        return tuple(_bound(term, binding) for term in getattr(self, role))

    def failure_facts(
        self, cause: FeedbackCause | str, args: Sequence[str], blocker: str | None = None
    ) -> tuple[Atom, ...]:
        """The facts the domain declares when the grounded action fails for `cause`: the rule of
        that cause, then the `any` rule. `blocker` is the scene object a collision was with."""
        if cause not in CAUSES or cause == FeedbackCause.ANY:
            raise UnknownNameError("failure cause", cause, CAUSES[:-1])
        binding = self.bind(args)
        atoms: list[Atom] = []
        for rule in self.on_failure:
            if rule.cause not in (cause, FeedbackCause.ANY):
                continue
            local = dict(binding)
            if rule.variable is not None:
                if blocker is None:
                    if rule.cause is FeedbackCause.ANY:
                        continue
                    message = f"the collision facts of {self.action} need the blocking object"
                    raise A2mlError(message)
                local[rule.variable] = blocker.lower()
            atoms.extend(f.ground(local) for f in rule.facts if _grounds(f, local))
        return tuple(dict.fromkeys(atoms))


def _bound(term: str, binding: Mapping[str, str]) -> str:
    return binding[term[1:]] if term.startswith("?") else term


def _grounds(pattern: FactPattern, binding: Mapping[str, str]) -> bool:
    return all(not a.startswith("?") or a[1:] in binding for a in pattern.args)


# ---- what the domain declares (from unified-planning's reading of it) -------------------------


@dataclass(frozen=True)
class _Vocabulary:
    actions: Mapping[str, tuple[tuple[str, str], ...]]  # action -> ((parameter, type), ...)
    predicates: Mapping[str, tuple[str, ...]]  # predicate -> parameter types
    constants: Mapping[str, str]  # constant -> type
    supertypes: Mapping[str, frozenset[str]]  # type -> itself and its ancestors

    @classmethod
    def of(cls, problem: Problem) -> _Vocabulary:
        supertypes: dict[str, frozenset[str]] = {}
        for user_type in problem.user_types:
            names, current = set(), user_type
            while current is not None:
                names.add(current.name)
                current = current.father
            supertypes[user_type.name] = frozenset(names)
        actions = {
            a.name: tuple((p.name, _type_name(p.type)) for p in a.parameters)
            for a in problem.actions
        }
        predicates = {
            f.name: tuple(_type_name(p.type) for p in f.signature)
            for f in problem.fluents
            if f.type.is_bool_type()
        }
        constants = {o.name: _type_name(o.type) for o in problem.all_objects}
        return cls(actions, predicates, constants, supertypes)

    def fits(self, type_name: str, slot: str) -> bool:
        """Whether a value of `type_name` may fill a slot of type `slot`."""
        return slot == "object" or slot in self.supertypes.get(type_name, {type_name})


def _type_name(up_type: object) -> str:
    return str(getattr(up_type, "name", "object"))


# ---- locating the comments --------------------------------------------------------------------


@dataclass(frozen=True)
class _Segment:
    line: int
    column: int  # 1-based column of text's first character
    text: str


@dataclass
class _Item:
    key: str
    at: Location  # of the '@'
    offset: int  # of the line's start in the file
    segments: list[_Segment]
    problem: str | None = None  # what is wrong with the line itself, raised once located

    def text(self, joiner: str = " ") -> str:
        return joiner.join(s.text for s in self.segments).strip()

    def start(self) -> Location:
        if self.segments:
            first = self.segments[0]
            return Location(self.at.source, first.line, first.column, self.at.field)
        return self.at


@dataclass(frozen=True)
class _Span:
    name: str
    start: int
    end: int


_HEADER = re.compile(r"\(\s*:action\s+([^\s()]+)", re.IGNORECASE)
_KEY = re.compile(r"@([A-Za-z][\w-]*)")


def _action_spans(code: str) -> list[_Span]:
    """Each `(:action NAME ...)` of `code` (the text with comments blanked) and its extent."""
    spans = []
    for match in _HEADER.finditer(code):
        depth, end = 0, len(code)
        for index in range(match.start(), len(code)):
            char = code[index]
            if char == "(":
                depth += 1
            elif char == ")":
                depth -= 1
                if depth == 0:
                    end = index
                    break
        spans.append(_Span(match.group(1).lower(), match.start(), end))
    return spans


def _items(text: str, source: str) -> tuple[list[_Item], list[_Span]]:
    lines = text.split("\n")
    code_lines, items = [], []
    offset = 0
    current: _Item | None = None
    for number, raw in enumerate(lines, start=1):
        line = raw.rstrip("\r")
        cut = line.find(";")
        code_lines.append(line if cut < 0 else line[:cut] + " " * (len(line) - cut))
        comment = "" if cut < 0 else line[cut:]
        own_line = cut >= 0 and not line[:cut].strip()
        body = comment[2:] if comment.startswith(";;") and not comment.startswith(";;;") else None
        stripped = body.lstrip() if body is not None else ""
        column = cut + 3 + (len(body) - len(stripped)) if body is not None else 0
        if body is not None and stripped.startswith("@"):
            at = Location(source, number, column)
            key = _KEY.match(stripped)
            if key is None:
                problem: str | None = f"'@' starts a key; valid keys: {', '.join(KEYS)}"
                items.append(_Item("", at, offset, [], problem))
                current = None
            else:
                value = stripped[key.end() :]
                value_column = column + key.end() + (len(value) - len(value.lstrip()))
                problem = None if own_line else "an annotation takes a line of its own"
                current = _Item(key.group(1).lower(), at, offset, [], problem)
                if value.strip():
                    current.segments.append(_Segment(number, value_column, value.strip()))
                items.append(current)
        elif current is not None and own_line and body is not None and stripped.strip():
            current.segments.append(_Segment(number, column, stripped.rstrip()))
        else:
            current = None
        offset += len(raw) + 1
    return items, _action_spans("\n".join(code_lines))


# ---- building an action's annotation ----------------------------------------------------------


def read_annotations(text: str, source: str, domain: Problem) -> dict[str, ActionAnnotation]:
    """The annotations of the domain `text` (already read by unified-planning into `domain`),
    by action name; unannotated actions are absent."""
    vocabulary = _Vocabulary.of(domain)
    items, spans = _items(text, source)
    by_action: dict[str, list[_Item]] = {}
    for item in items:
        owner = next((s for s in spans if s.start < item.offset <= s.end), None)
        if owner is None:
            if item.problem is not None:
                raise InputError(item.problem, item.at)
            message = f"@{item.key} is outside any action; annotations go inside (:action ...)"
            raise InputError(message, item.at)
        item.at = Location(source, item.at.line, item.at.column, f"action {owner.name}")
        if item.problem is not None:
            raise InputError(item.problem, item.at)
        by_action.setdefault(owner.name, []).append(item)
    result = {}
    for name, action_items in by_action.items():
        if name not in vocabulary.actions:  # a header in a nested form the reader skipped
            raise InputError(f"no action {name} in the domain", action_items[0].at)
        result[name] = _Builder(name, vocabulary, source).build(action_items)
    return result


class _Builder:
    def __init__(self, action: str, vocabulary: _Vocabulary, source: str) -> None:
        self.action = action
        self.vocabulary = vocabulary
        self.source = source
        self.field = f"action {action}"
        self.parameters = dict(vocabulary.actions[action])

    def at(self, line: int | None, column: int | None) -> Location:
        return Location(self.source, line, column, self.field)

    def build(self, items: list[_Item]) -> ActionAnnotation:
        seen: dict[str, _Item] = {}
        values: dict[str, object] = {role: () for role in ROLES}
        rules: list[FailureRule] = []
        for item in items:
            if item.key not in KEYS:
                message = f"unknown key @{item.key}; valid keys: {', '.join(KEYS)}"
                raise InputError(message, item.at)
            if item.key in seen and item.key != "on-failure":
                first = seen[item.key].at.line
                raise InputError(f"@{item.key} is given twice (first at line {first})", item.at)
            seen[item.key] = item
            if not item.segments:
                raise InputError(f"@{item.key} needs a value", item.at)
            if item.key in ("gc", "pc"):
                values[item.key] = self.constraint(item)
            elif item.key in ROLES:
                values[item.key] = self.objects(item)
            elif item.key == "backend":
                values["backend"] = self.backend(item)
            else:
                rule = self.rule(item)
                twice = next((r for r in rules if r.cause == rule.cause), None)
                if twice is not None:
                    message = f"@on-failure {rule.cause} is given twice"
                    raise InputError(f"{message} (first at line {twice.location.line})", item.at)
                rules.append(rule)
        gc = cast(GoalConstraint, values.get("gc", GoalConstraint()))
        pc = cast(PathConstraint, values.get("pc", PathConstraint()))
        where = (seen.get("pc") or seen.get("gc") or items[0]).at
        action_type = self.action_type(gc, pc, where)
        self.check_roles(values, seen)
        return ActionAnnotation(
            action=self.action,
            parameters=tuple(self.parameters),
            gc=gc,
            pc=pc,
            action_type=action_type,
            gc_text=seen["gc"].text() if "gc" in seen else "void",
            pc_text=seen["pc"].text() if "pc" in seen else "void",
            carries=cast(tuple, values["carries"]),
            grasps=cast(tuple, values["grasps"]),
            releases=cast(tuple, values["releases"]),
            removes=cast(tuple, values["removes"]),
            backend=cast(Backend, values.get("backend", "auto")),
            on_failure=tuple(rules),
            location=items[0].at,
        )

    # -- @gc, @pc: the language layer parses, at the file's own lines and columns

    def constraint(self, item: _Item) -> GoalConstraint | PathConstraint:
        padded, line = [], 1
        for segment in item.segments:
            padded.append("\n" * (segment.line - line) + " " * (segment.column - 1) + segment.text)
            line = segment.line
        text = "".join(padded)
        try:
            value: GoalConstraint | PathConstraint
            if item.key == "gc":
                value = parse(text, source=self.source, start="goal_constraint")
            else:
                value = parse(text, source=self.source, start="path_constraint")
        except A2mlSyntaxError as error:
            raise self.relocated(error, item) from None
        except InputError as error:
            raise self.relocated(error, item) from None
        except A2mlError as error:
            raise InputError(str(error), item.start()) from None
        for parameter in _parameters_in(value):
            if parameter.name not in self.parameters:
                location = parameter.location or item.start()
                where = self.at(location.line, location.column)
                raise InputError(self.undeclared(f"?{parameter.name}"), where)
        return value

    def relocated(self, error: InputError, item: _Item) -> InputError:
        line, column = error.location.line, error.location.column
        where = self.at(line, column) if line is not None else item.start()
        if isinstance(error, A2mlSyntaxError):
            message = error.message.split("; expected one of:")[0]
            return A2mlSyntaxError(message, where, error.expected)
        return InputError(error.message, where)

    def undeclared(self, term: str) -> str:
        declared = " ".join(f"?{p}" for p in self.parameters) or "none"
        return f"{term} is not a parameter of {self.action} (its parameters: {declared})"

    @staticmethod
    def action_type(gc: GoalConstraint, pc: PathConstraint, where: Location) -> ActionType:
        """The action type of fig. 3 the pair (GC, PC) makes (`classify`), or a located error."""
        if gc.is_void and pc.is_void:
            message = "GC and PC are both void: no action type (fig. 3); an action without"
            raise InputError(f"{message} motion takes no annotations", where)
        try:
            return classify(gc, pc).type
        except LanguageRuleError as error:
            raise InputError(str(error), where) from None

    # -- @carries, @grasps, @releases, @removes

    def objects(self, item: _Item) -> tuple[str, ...]:
        terms = []
        for token in _tokens(item, re.compile(r"\S+")):
            terms.append(self.term(token, item.key))
        return tuple(terms)

    def term(self, token: _Token, key: str, extra: Mapping[str, str] | None = None) -> str:
        """A '?parameter' of the action (or a variable of `extra`) or a domain constant."""
        text = token.text.lower()
        where = self.at(token.line, token.column)
        if text.startswith("?"):
            if text[1:] in self.parameters or (extra and text[1:] in extra):
                return text
            raise InputError(self.undeclared(text), where)
        if text not in self.vocabulary.constants:
            constants = ", ".join(self.vocabulary.constants) or "none"
            message = (
                f"@{key}: {text} is neither a ?parameter nor a constant (constants: {constants})"
            )
            raise InputError(message, where)
        return text

    def check_roles(self, values: dict[str, object], seen: dict[str, _Item]) -> None:
        for first, second in (("grasps", "releases"), ("grasps", "removes")):
            both = set(cast(tuple, values[first])) & set(cast(tuple, values[second]))
            if both:
                message = f"{' '.join(sorted(both))} cannot be both @{first} and @{second}"
                raise InputError(message, seen[second].at)

    def backend(self, item: _Item) -> str:
        value = item.text().lower()
        if value not in BACKENDS:
            message = f"unknown backend {value!r}; valid: {', '.join(BACKENDS)}"
            raise InputError(message, item.start())
        return value

    # -- @on-failure cause => atoms

    def rule(self, item: _Item) -> FailureRule:
        tokens = _tokens(item, re.compile(r"=>|[()]|[^\s()=]+|="))
        reader = _TokenReader(tokens, item, self)
        cause = reader.take("a failure cause")
        name = cause.text.lower()
        if name not in CAUSES:
            message = f"unknown failure cause {cause.text!r}; valid: {', '.join(CAUSES)}"
            raise InputError(message, self.at(cause.line, cause.column))
        variable = None
        if reader.peek("("):
            opening = reader.take("'('")
            if name != FeedbackCause.COLLISION:
                message = f"{name} takes no variable; only collision(?v) names the blocker"
                raise InputError(message, self.at(opening.line, opening.column))
            token = reader.take("a variable such as ?other")
            variable = token.text.lower()
            where = self.at(token.line, token.column)
            if not variable.startswith("?"):
                raise InputError(
                    f"the blocker is a new variable such as ?other, got {variable}", where
                )
            variable = variable[1:]
            if variable in self.parameters:
                message = f"?{variable} is a parameter of {self.action}; name the blocker anew"
                raise InputError(message, where)
            reader.expect(")")
        reader.expect("=>")
        facts = []
        while reader.more():
            facts.append(self.pattern(reader, variable))
        if not facts:
            raise InputError("@on-failure declares at least one fact after '=>'", reader.end())
        location = self.at(cause.line, cause.column)
        return FailureRule(FeedbackCause(name), variable, tuple(facts), location)

    def pattern(self, reader: _TokenReader, variable: str | None) -> FactPattern:
        opening = reader.expect("(")
        head = reader.take("a predicate")
        predicate = head.text.lower()
        where = self.at(head.line, head.column)
        if predicate in ("not", "and", "or"):
            raise InputError(
                "@on-failure facts are positive atoms such as (obstructs ?o ?b)", where
            )
        if predicate not in self.vocabulary.predicates:
            known = ", ".join(self.vocabulary.predicates) or "none"
            raise InputError(
                f"the domain declares no predicate {predicate} (it has: {known})", where
            )
        extra = {variable: "object"} if variable else {}
        args, tokens = [], []
        while not reader.peek(")"):
            token = reader.take("')'")
            if token.text in ("(", "=>"):
                raise InputError(
                    f"unexpected {token.text!r} in an atom", self.at(token.line, token.column)
                )
            args.append(self.term(token, "on-failure", extra))
            tokens.append(token)
        reader.expect(")")
        slots = self.vocabulary.predicates[predicate]
        if len(args) != len(slots):
            message = f"{predicate} takes {len(slots)} arguments, got {len(args)}"
            raise InputError(message, self.at(opening.line, opening.column))
        for arg, token, slot in zip(args, tokens, slots, strict=True):
            if arg.startswith("?") and arg[1:] == variable:
                continue  # the blocker's type is the scene's; checked when the fact is added
            kind = (
                self.parameters[arg[1:]] if arg.startswith("?") else self.vocabulary.constants[arg]
            )
            if not self.vocabulary.fits(kind, slot):
                message = f"{arg} is a {kind}, but {predicate} takes a {slot} there"
                raise InputError(message, self.at(token.line, token.column))
        return FactPattern(predicate, tuple(args))


@dataclass(frozen=True)
class _Token:
    text: str
    line: int
    column: int


def _tokens(item: _Item, pattern: re.Pattern[str]) -> list[_Token]:
    return [
        _Token(match.group(0), segment.line, segment.column + match.start())
        for segment in item.segments
        for match in pattern.finditer(segment.text)
    ]


class _TokenReader:
    def __init__(self, tokens: list[_Token], item: _Item, builder: _Builder) -> None:
        self.tokens, self.index, self.item, self.builder = tokens, 0, item, builder

    def more(self) -> bool:
        return self.index < len(self.tokens)

    def peek(self, text: str) -> bool:
        return self.more() and self.tokens[self.index].text == text

    def end(self) -> Location:
        if not self.tokens:
            return self.item.start()
        last = self.tokens[-1]
        return self.builder.at(last.line, last.column + len(last.text))

    def take(self, expected: str) -> _Token:
        if not self.more():
            raise InputError(f"unexpected end of @on-failure; expected {expected}", self.end())
        token = self.tokens[self.index]
        self.index += 1
        return token

    def expect(self, text: str) -> _Token:
        token = self.take(f"'{text}'")
        if token.text != text:
            where = self.builder.at(token.line, token.column)
            raise InputError(f"unexpected {token.text!r} in @on-failure; expected '{text}'", where)
        return token


def _parameters_in(value: object) -> Iterator[Parameter]:
    """Every `?name` parameter inside a parsed constraint (a tree of frozen dataclasses)."""
    if isinstance(value, Parameter):
        yield value
    elif isinstance(value, (tuple, list)):
        for item in value:
            yield from _parameters_in(item)
    elif is_dataclass(value) and not isinstance(value, type):
        for f in fields(value):
            yield from _parameters_in(getattr(value, f.name))
