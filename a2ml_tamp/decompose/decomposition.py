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

from collections.abc import Mapping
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
from a2ml_tamp.motion.values import goal_primitive, goal_values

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


def _infeasible(
    classification: Classification,
    goal: GoalConstraint,
    path: PathConstraint,
    results: tuple[OptimisationResult, ...],
    reason: str,
    kind: str,
) -> Decomposition:
    return Decomposition(
        classification.type,
        goal,
        path,
        None,
        results,
        (classification.note,) if classification.note else (),
        feasible=False,
        reasons={"cause": f"{reason} ({kind})", "kind": kind},
    )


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
    q_start = np.asarray(q_start, dtype=float)
    notes = [classification.note] if classification.note else []
    results: list[OptimisationResult] = []

    searches: list[ConfigurationSearch] = []

    def search(seed_q: np.ndarray) -> ConfigurationSearch:
        searches.append(ConfigurationSearch(arm, clearance, safety_distance, seed_q))
        return searches[-1]

    if kind is ActionType.I:
        assert path.primitive is not None
        space = primitive_space(path.primitive)
        ms1 = _hold_rest(path.primitive, space)
        return Decomposition(
            kind, goal, path, Action((ms1,)), notes=tuple(notes), soft_holds=(_rest_of(ms1),)
        )

    g1 = goal.primary
    assert g1 is not None
    if kind is ActionType.II and classification.same_space_path:
        assert path.primitive is not None
        space = primitive_space(g1, None) if g1.space else primitive_space(path.primitive)
        taken = g1.variables + path.primitive.variables
        rest = _rest(space, taken)
        rest_basics = path.primitive.basics + tuple(BasicPrimitive.held(v) for v in rest)
        action = Action((_segment(g1, Primitive(rest_basics)),))
        return Decomposition(
            kind, goal, path, action, notes=tuple(notes), soft_holds=(frozenset(rest),)
        )
    if kind is ActionType.II:
        ms1 = _hold_rest(g1, primitive_space(g1))
        return Decomposition(
            kind, goal, path, Action((ms1,)), notes=tuple(notes), soft_holds=(_rest_of(ms1),)
        )

    g2 = goal.secondary
    g1_space = primitive_space(g1, g2 if g2 is not None else path.primitive)
    g1_values = goal_values(g1)
    approached = False

    if kind in (ActionType.III, ActionType.VI, ActionType.VII):
        assert g2 is not None
        first = opt1(arm, g1, g1_space, g2, search(q_start), rng_seed=seed)
        results.append(first)
        if not first.feasible:
            return _infeasible(
                classification,
                goal,
                path,
                tuple(results),
                "no configuration within the limits and clear of obstacles realises G1",
                searches[-1].infeasibility_kind,
            )
        if first.approached_only(tolerance):
            approached = True
            notes.append(f"G2 could only be approached (Opt1 residuals {_fmt(first.residuals)})")
        completion = dict(first.values)
        if kind is ActionType.III:
            ms1 = _hold_rest(g1, g1_space)
            ms2 = _segment(_held(list(g1.variables)), goal_primitive(completion))
            return Decomposition(
                kind,
                goal,
                path,
                Action((ms1, ms2)),
                tuple(results),
                tuple(notes),
                approached_only=approached,
                predicted_q=first.q,
                soft_holds=(_rest_of(ms1), frozenset()),
            )
        target = {**g1_values, **completion}
    else:
        completion = {}
        target = g1_values

    # IV, V, VI, VII: the path constraint and Opt2
    assert path.primitive is not None
    path_space = primitive_space(path.primitive, g1)
    second = opt2(
        arm,
        target,
        g1_space,
        path.primitive,
        path_space,
        search(q_start),
        rng_seed=seed,
        then_reachable=g1_values if kind is ActionType.VII else None,
    )
    results.append(second)
    if not second.feasible or second.size is None:
        return _infeasible(
            classification,
            goal,
            path,
            tuple(results),
            "no end of the path lies within the limits and clear of obstacles",
            searches[-1].infeasibility_kind,
        )
    free = dict(second.values)  # empty when the path covers its whole space
    ms1 = _segment(_sized(path.primitive, second.size), goal_primitive(free) if free else None)
    hard = kind in (ActionType.IV, ActionType.VI)
    if second.approached_only(tolerance):
        which = "G1" if kind in (ActionType.IV, ActionType.V) else "G1 ∪ G4"
        if hard:
            approached = True
            notes.append(
                f"{which} could only be approached under the hard path "
                f"(Opt2 residuals {_fmt(second.residuals)})"
            )
        else:
            notes.append(
                f"the soft path ends {_fmt(second.residuals)} from {which}; later segments reach it"
            )
    if hard:
        return Decomposition(
            kind,
            goal,
            path,
            Action((ms1,)),
            tuple(results),
            tuple(notes),
            approached_only=approached,
            predicted_q=second.q,
        )
    assert second.q is not None
    if kind is ActionType.V:
        g4 = nearest_completion(arm, g1_values, g1_space, second.q, search(second.q))
        results.append(g4)
        if not g4.feasible:
            return _infeasible(
                classification,
                goal,
                path,
                tuple(results),
                "no configuration within the limits realises G1 near the end of the path",
                searches[-1].infeasibility_kind,
            )
        ms2 = _segment(g1, goal_primitive(dict(g4.values)))
        return Decomposition(
            kind,
            goal,
            path,
            Action((ms1, ms2)),
            tuple(results),
            tuple(notes),
            approached_only=approached,
            predicted_q=g4.q,
            soft_path=True,
        )
    # VII (eq. 12)
    ms2 = _hold_rest(g1, g1_space)
    ms3 = _segment(_held(list(g1.variables)), goal_primitive(completion))
    return Decomposition(
        kind,
        goal,
        path,
        Action((ms1, ms2, ms3)),
        tuple(results),
        tuple(notes),
        approached_only=approached,
        predicted_q=results[0].q,
        soft_holds=(frozenset(), _rest_of(ms2), frozenset()),
        soft_path=True,
    )


def _fmt(values: Mapping[str, float]) -> str:
    return ", ".join(f"{k} {v:.3g}" for k, v in values.items())
