"""Decomposition of an action into movement segments by its type (sec. 5.2, fig. 3, eq. 12).

Per type, the segments and who fills each parameter (G: goal, P: path, MP⁻: the other
variables of MP's space; S and T of every primitive):

- I    MS1 = P^p(P, S) +Pa P⁻^p(void)                      — S given by the user.
- II   MS1 = G^g(G) +Pa G⁻^p(void)                          — nothing to compute.
       (footnote 3: a goal and a path of one space: MS1 = G^g(G) +Pa [P^p(P, S) +Pa rest^p(void)].)
- III  MS1 = G1^g(G1) +Pa G1⁻^p(void);  MS2 = G1^p(void) +Pa G1⁻^g(G3);  G3 = Opt1(G1, G2).
- IV   MS1 = P2^p(P2, S2) +Pa P2⁻^g(G3);  (S2, G3) = Opt2(G1, P2).
- V    MS1 as IV;  MS2 = G1^g(G1) +Pa G1⁻^g(G4);  G4 = the rest of G1's space whose
       configuration is nearest (joint space) to MS1's end (sec. 5.2: "minimizing the arm
       configuration error relative to the goal arm configuration of MS1").
- VI   G4 = Opt1(G1, G2);  (S3, G5) = Opt2(G1 ∪ G4, P3);  MS1 = P3^p(P3, S3) +Pa P3⁻^g(G5).
- VII  as VI, then MS2 = G1^g(G1) +Pa G1⁻^p(void);  MS3 = G1^p(void) +Pa G1⁻^g(G4)   (eq. 12).

In a table — the parameter, who fills it (`decompose`), and the segment solver the executor
uses by default (`a2ml_tamp.execution.plan_action`, sec. 5.3: the QP for a segment with a
path-constrained primitive, a held 'void' variable included; the RRT for an all-goal one;
the other when the first does not reach the segment's end):

| type | segment | parameters and who fills them                       | default solver |
|------|---------|-----------------------------------------------------|----------------|
| I    | MS1     | P, S: the user; the rest held                        | QP             |
| II   | MS1     | G: the user; the rest held                           | QP             |
| III  | MS1     | G1: the user; G1⁻ held                               | QP             |
|      | MS2     | G1 held; G3 (G1⁻'s goal): Opt1                       | QP             |
| IV   | MS1     | P2: the user; S2 and G3 (P2⁻'s goal): Opt2           | QP             |
| V    | MS1     | as IV (S2, G3 by Opt2 towards G1)                    | QP             |
|      | MS2     | G1: the user; G4 (G1⁻'s goal): nearest_completion    | RRT            |
| VI   | MS1     | P3: the user; S3, G5 (P3⁻'s goal): Opt2 to G1 ∪ G4, G4 by Opt1 | QP  |
| VII  | MS1     | as VI, and G1 reachable after it (below)             | QP             |
|      | MS2     | G1: the user; G1⁻ held                               | QP             |
|      | MS3     | G1 held; G4 (G1⁻'s goal): Opt1                       | QP             |

Every T is left unknown here and set by the executor from the segment's actual start (eq.
9's distance D and a nominal peak speed, `execution.timing`), unless the user wrote it; the
+Tr overlaps likewise (20 % of the shorter segment by default).

Readings where the paper leaves a choice: VI is "III + IV" with the hard path ending the
action (no segment may leave it); in VI/VII, Opt2 aims at the complete state G1 ∪ G4 (eq. 14);
in VII, Opt2 also takes MS2's end as a hard constraint — G1 must be realisable (within the
limits, clear) with the rest of G1's space where MS1 leaves it, since MS2 holds it; a lone
O_w goal or path takes the CPSA space unless the other constraint fixes the space.

The "keep the rest constant" parts the rules add (MP⁻^p(void) of I, II, III's MS1, VII's MS2)
are *soft holds*: sec. 5.2 wants them unchanged, but where that cannot be done while the
segment's goal is reached, the goal wins (the executor weights them low in the QP and
accepts their drift). The variables a user's path constraint holds — and G1's variables held
in III's MS2 and VII's MS3, the higher-priority goal already reached — are not soft.

Every optimiser result is kept, with its residuals, and the decomposition says when the
lower-priority goal (III, VI, VII: G2; IV, VI: G1 under the hard path) could only be
approached. An optimiser that finds no feasible configuration (reach, joint limits,
clearance) makes the decomposition infeasible — a result, not an exception.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field

import numpy as np

from a2ml_tamp.arm import Arm
from a2ml_tamp.decompose.optimizers import (
    ClearanceFunction,
    ConfigurationSearch,
    OptimisationResult,
    nearest_completion,
    opt1,
    opt2,
)
from a2ml_tamp.errors import LanguageRuleError
from a2ml_tamp.language import (
    Action,
    BasicPrimitive,
    GoalConstraint,
    PathConstraint,
    Primitive,
    Segment,
    Space,
    StateVariable,
    Void,
    complete_variables,
)
from a2ml_tamp.motion.action_types import ActionType, Classification, classify, primitive_space
from a2ml_tamp.motion.state_values import Values, goal_primitive, goal_values

DEFAULT_TOLERANCE = 1e-3  # scaled residual below which a goal counts as reached (1 mm / 1 mrad)


@dataclass(frozen=True, eq=False)
class Decomposition:
    """An action broken into segments with every geometric parameter computed."""

    type: ActionType
    goal: GoalConstraint
    path: PathConstraint
    action: Action | None  # None when infeasible
    optimisations: tuple[OptimisationResult, ...] = ()
    notes: tuple[str, ...] = ()
    feasible: bool = True
    approached_only: bool = False
    predicted_q: np.ndarray | None = None
    reasons: Mapping[str, str] = field(default_factory=dict)
    soft_holds: tuple[frozenset[StateVariable], ...] = ()
    soft_path: bool = False  # V, VII: MS1's path may stop short; later segments reach G1

    def soft_hold(self, index: int) -> frozenset[StateVariable]:
        """The variables segment `index` holds only as far as its goal allows."""
        return self.soft_holds[index] if index < len(self.soft_holds) else frozenset()

    @property
    def segments(self) -> tuple[Segment, ...]:
        return self.action.segments if self.action is not None else ()


def _held(variables: tuple[StateVariable, ...] | list[StateVariable]) -> Primitive:
    return Primitive(tuple(BasicPrimitive.held(v) for v in variables))


def _sized(path: Primitive, size: float) -> Primitive:
    """The path with S on every non-void part (one S per path constraint, eq. 6)."""
    basics = []
    for basic in path.basics:
        if isinstance(basic.feature, Void):
            basics.append(BasicPrimitive.held(basic.variable, basic.duration))
        else:
            basics.append(
                BasicPrimitive.path_constrained(basic.variable, basic.feature, size, basic.duration)
            )
    return Primitive(tuple(basics))


def _rest(space: Space, taken: tuple[StateVariable, ...]) -> list[StateVariable]:
    return [v for v in complete_variables(space) if v not in taken]


def _segment(mp: Primitive, rest: Primitive | None) -> Segment:
    return Segment(mp, rest if rest is not None and rest.basics else None)


def _rest_of(segment: Segment) -> frozenset[StateVariable]:
    """The variables a _hold_rest segment holds (its complement)."""
    return (
        frozenset(segment.complement.variables) if segment.complement is not None else frozenset()
    )


def _hold_rest(mp: Primitive, space: Space) -> Segment:
    rest = _rest(space, mp.variables)
    return _segment(mp, _held(rest) if rest else None)


class _Infeasible(Exception):
    """An optimiser found no feasible configuration: carries the infeasible decomposition
    that `decompose` returns (a result, not an exception, to its callers)."""

    def __init__(self, decomposition: Decomposition) -> None:
        super().__init__(decomposition.reasons.get("cause", "infeasible"))
        self.decomposition = decomposition


@dataclass
class _Decomposer:
    """One call of `decompose`: the action's constraints and start, the optimisers' settings,
    and what the type's handler gathers (optimiser results, notes, whether a lower-priority
    goal could only be approached)."""

    arm: Arm
    goal: GoalConstraint
    path: PathConstraint
    q_start: np.ndarray
    classification: Classification
    clearance: ClearanceFunction | None
    safety_distance: float
    tolerance: float
    seed: int
    notes: list[str] = field(default_factory=list)
    results: list[OptimisationResult] = field(default_factory=list)
    approached: bool = False

    @property
    def kind(self) -> ActionType:
        return self.classification.type

    @property
    def g1(self) -> Primitive:
        """The goal constraint's primary primitive G1 (types II-VII have one)."""
        assert self.goal.primary is not None
        return self.goal.primary

    @property
    def p(self) -> Primitive:
        """The path constraint's primitive P (types I, IV-VII, and II's footnote 3)."""
        assert self.path.primitive is not None
        return self.path.primitive

    @property
    def g1_space(self) -> Space:
        """G1's space, told by G2 or else the path when G1 does not name it."""
        g2 = self.goal.secondary
        return primitive_space(self.g1, g2 if g2 is not None else self.path.primitive)

    def search(self, seed_q: np.ndarray) -> ConfigurationSearch:
        """A configuration search for one optimiser, seeded at `seed_q`, for a motion from
        the action's start (a joint the start has within the limit margin may stay there)."""
        return ConfigurationSearch(
            self.arm, self.clearance, self.safety_distance, seed_q, start=self.q_start
        )

    def infeasible(self, reason: str, search: ConfigurationSearch) -> _Infeasible:
        """The stop of an optimiser that found nothing, with the search's cause kind."""
        kind = search.infeasibility_kind
        note = self.classification.note
        return _Infeasible(
            Decomposition(
                type=self.kind,
                goal=self.goal,
                path=self.path,
                action=None,
                optimisations=tuple(self.results),
                notes=(note,) if note else (),
                feasible=False,
                reasons={"cause": f"{reason} ({kind})", "kind": kind},
            )
        )

    def done(
        self,
        segments: tuple[Segment, ...],
        *,
        predicted_q: np.ndarray | None = None,
        soft_holds: tuple[frozenset[StateVariable], ...] = (),
        soft_path: bool = False,
    ) -> Decomposition:
        """The feasible decomposition into `segments`."""
        return Decomposition(
            type=self.kind,
            goal=self.goal,
            path=self.path,
            action=Action(segments),
            optimisations=tuple(self.results),
            notes=tuple(self.notes),
            approached_only=self.approached,
            predicted_q=predicted_q,
            soft_holds=soft_holds,
            soft_path=soft_path,
        )

    def completion_by_opt1(self, same_branch: bool = False) -> OptimisationResult:
        """G3 (III) or G4 (VI, VII) = Opt1(G1, G2): the rest of G1's space nearest G2;
        `same_branch`: on the IK branch of the start if any such completion is feasible."""
        g2 = self.goal.secondary
        assert g2 is not None
        search = self.search(self.q_start)
        first = None
        if same_branch:
            search.branch = self.arm.branch_of(self.q_start)
            first = opt1(self.arm, self.g1, self.g1_space, g2, search, rng_seed=self.seed)
            search = self.search(self.q_start)
        if first is None or not first.feasible:
            first = opt1(self.arm, self.g1, self.g1_space, g2, search, rng_seed=self.seed)
        self.results.append(first)
        if not first.feasible:
            reason = "no configuration within the limits and clear of obstacles realises G1"
            raise self.infeasible(reason, search)
        if first.approached_only(self.tolerance):
            self.approached = True
            self.notes.append(
                f"G2 could only be approached (Opt1 residuals {_fmt(first.residuals)})"
            )
        return first

    def path_by_opt2(
        self,
        target: Values,
        *,
        hard: bool,
        aim: str,
        then_reachable: Values | None = None,
    ) -> tuple[Segment, OptimisationResult]:
        """MS1 = P^p(P, S) +Pa P⁻^g(G) with (S, G) = Opt2(`target`, P) (eq. 13-14); `hard`:
        the path ends the action (IV, VI), so a target only approached is reported as such."""
        search = self.search(self.q_start)
        second = opt2(
            self.arm,
            target,
            self.g1_space,
            self.p,
            primitive_space(self.p, self.g1),
            search,
            rng_seed=self.seed,
            then_reachable=then_reachable,
        )
        self.results.append(second)
        if not second.feasible or second.size is None:
            reason = "no end of the path lies within the limits and clear of obstacles"
            raise self.infeasible(reason, search)
        free = dict(second.values)  # empty when the path covers its whole space
        ms1 = _segment(_sized(self.p, second.size), goal_primitive(free) if free else None)
        if second.approached_only(self.tolerance):
            residuals = _fmt(second.residuals)
            if hard:
                self.approached = True
                self.notes.append(
                    f"{aim} could only be approached under the hard path "
                    f"(Opt2 residuals {residuals})"
                )
            else:
                self.notes.append(
                    f"the soft path ends {residuals} from {aim}; later segments reach it"
                )
        return ms1, second


def _type_i(d: _Decomposer) -> Decomposition:
    """I: MS1 = P^p(P, S) +Pa P⁻^p(void), S given by the user."""
    ms1 = _hold_rest(d.p, primitive_space(d.p))
    return d.done((ms1,), soft_holds=(_rest_of(ms1),))


def _type_ii(d: _Decomposer) -> Decomposition:
    """II: MS1 = G^g(G) +Pa G⁻^p(void); footnote 3 (a goal and a path of one space):
    MS1 = G^g(G) +Pa [P^p(P, S) +Pa rest^p(void)]."""
    g1 = d.g1
    if not d.classification.same_space_path:
        ms1 = _hold_rest(g1, primitive_space(g1))
        return d.done((ms1,), soft_holds=(_rest_of(ms1),))
    space = primitive_space(g1, None) if g1.space else primitive_space(d.p)
    rest = _rest(space, g1.variables + d.p.variables)
    rest_basics = d.p.basics + tuple(BasicPrimitive.held(v) for v in rest)
    return d.done((_segment(g1, Primitive(rest_basics)),), soft_holds=(frozenset(rest),))


def _type_iii(d: _Decomposer) -> Decomposition:
    """III: MS1 = G1^g(G1) +Pa G1⁻^p(void); MS2 = G1^p(void) +Pa G1⁻^g(G3), G3 = Opt1(G1, G2)."""
    first = d.completion_by_opt1()
    ms1 = _hold_rest(d.g1, d.g1_space)
    ms2 = _segment(_held(list(d.g1.variables)), goal_primitive(dict(first.values)))
    return d.done((ms1, ms2), predicted_q=first.q, soft_holds=(_rest_of(ms1), frozenset()))


def _type_iv(d: _Decomposer) -> Decomposition:
    """IV: MS1 = P2^p(P2, S2) +Pa P2⁻^g(G3), (S2, G3) = Opt2(G1, P2)."""
    ms1, second = d.path_by_opt2(goal_values(d.g1), hard=True, aim="G1")
    return d.done((ms1,), predicted_q=second.q)


def _type_v(d: _Decomposer) -> Decomposition:
    """V: MS1 as IV; MS2 = G1^g(G1) +Pa G1⁻^g(G4), G4 the rest of G1's space nearest (joint
    space) to MS1's end."""
    g1_values = goal_values(d.g1)
    ms1, second = d.path_by_opt2(g1_values, hard=False, aim="G1")
    assert second.q is not None
    search = d.search(second.q)
    g4 = nearest_completion(d.arm, g1_values, d.g1_space, second.q, search)
    d.results.append(g4)
    if not g4.feasible:
        reason = "no configuration within the limits realises G1 near the end of the path"
        raise d.infeasible(reason, search)
    ms2 = _segment(d.g1, goal_primitive(dict(g4.values)))
    return d.done((ms1, ms2), predicted_q=g4.q, soft_path=True)


def _type_vi(d: _Decomposer) -> Decomposition:
    """VI: G4 = Opt1(G1, G2); (S3, G5) = Opt2(G1 ∪ G4, P3); MS1 = P3^p(P3, S3) +Pa P3⁻^g(G5)."""
    first = d.completion_by_opt1()
    target = {**goal_values(d.g1), **dict(first.values)}
    ms1, second = d.path_by_opt2(target, hard=True, aim="G1 ∪ G4")
    return d.done((ms1,), predicted_q=second.q)


def _type_vii(d: _Decomposer) -> Decomposition:
    """VII (eq. 12): MS1 as VI with G1 reachable after it; MS2 = G1^g(G1) +Pa G1⁻^p(void);
    MS3 = G1^p(void) +Pa G1⁻^g(G4), G4 on the start's IK branch where it can be: MS3 holds
    G1, and the configurations of a held G1 (its self-motion) on one branch do not reach
    another's (Centauro's point-at of the lift in wave_and_point: G4 on another branch,
    MS3 stalled on j_arm2_3 and the RRT found no way in 8 s)."""
    first = d.completion_by_opt1(same_branch=True)
    g1_values = goal_values(d.g1)
    completion = dict(first.values)
    target = {**g1_values, **completion}
    ms1, second = d.path_by_opt2(target, hard=False, aim="G1 ∪ G4", then_reachable=g1_values)
    assert second.q is not None
    ms2 = _hold_rest(d.g1, d.g1_space)
    ms3 = _segment(_held(list(d.g1.variables)), goal_primitive(completion))
    return d.done(
        (ms1, ms2, ms3),
        predicted_q=first.q,
        soft_holds=(frozenset(), _rest_of(ms2), frozenset()),
        soft_path=True,
    )


_HANDLERS: dict[ActionType, Callable[[_Decomposer], Decomposition]] = {
    ActionType.I: _type_i,
    ActionType.II: _type_ii,
    ActionType.III: _type_iii,
    ActionType.IV: _type_iv,
    ActionType.V: _type_v,
    ActionType.VI: _type_vi,
    ActionType.VII: _type_vii,
}
"""The decomposition rule of each action type (sec. 5.2, fig. 3; the module docstring)."""


def decompose(
    arm: Arm,
    goal: GoalConstraint,
    path: PathConstraint,
    q_start: np.ndarray,
    *,
    clearance: ClearanceFunction | None = None,
    safety_distance: float = 0.01,
    tolerance: float = DEFAULT_TOLERANCE,
    seed: int = 0,
) -> Decomposition:
    """The segments of the action with constraints GC(A) = `goal`, PC(A) = `path`, from
    configuration `q_start` (needed by the optimisers: the path starts there, and IK is
    seeded there). `clearance(q)` [m] makes obstacle clearance a hard constraint of Opt1/Opt2
    (at least `safety_distance`); joint limits always are."""
    if not goal.is_complete():
        raise LanguageRuleError("GC(A) has unknown goal values: ground it first", "sec. 5.2")
    classification = classify(goal, path)
    kind = classification.type
    if (kind is ActionType.I or classification.same_space_path) and not path.is_complete():
        # classify checked that P and S are written; here their values must be numbers
        raise LanguageRuleError("PC(A) has unknown path values: ground it first", "sec. 5.2")
    decomposer = _Decomposer(
        arm=arm,
        goal=goal,
        path=path,
        q_start=np.asarray(q_start, dtype=float),
        classification=classification,
        clearance=clearance,
        safety_distance=safety_distance,
        tolerance=tolerance,
        seed=seed,
        notes=[classification.note] if classification.note else [],
    )
    try:
        return _HANDLERS[kind](decomposer)
    except _Infeasible as stop:
        return stop.decomposition


def _fmt(values: Mapping[str, float]) -> str:
    return ", ".join(f"{k} {v:.3g}" for k, v in values.items())
