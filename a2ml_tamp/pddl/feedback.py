"""Geometric failures made symbolic (Cambon et al. 2009): the changes to a unified-planning
problem that the feedback loop makes, each on a copy, through UP's problem API.

- `forbid`: a fresh predicate `(a2ml-refuted-<action> <params>)`, its negation added to the
  action's precondition, the ground fact true in the state, and every action deleting that
  ground fact (constant arguments, so the domain stays STRIPS). The grounded action is blocked
  from that state until any other grounded action is applied, i.e. until the world changes.
  (The refuted action deletes it too: its other groundings change the world as well, and the
  refuted grounding itself cannot run.) The actions named `motionless` (purely symbolic: no
  motion, the world as it was) do not delete it: after one the failure stands as it was.
- `with_state`: the same problem from another state (the facts a failure cause declares are
  added to a state this way).
- `state_after`: the state a plan prefix leads to, by UP's sequential simulator.

States are sets of true ground atoms (closed world); numeric fluents keep their initial values.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from typing import TYPE_CHECKING

from a2ml_tamp.errors import InputError, Location, UnknownNameError
from a2ml_tamp.pddl.atoms import Atom, GroundAction, State

if TYPE_CHECKING:
    from unified_planning.model import FNode, Object, Problem

REFUTED_PREFIX = "a2ml-refuted-"


def refuted_predicate(action: str) -> str:
    """The name of the predicate that forbids groundings of `action`."""
    return REFUTED_PREFIX + action


def atom_of(node: FNode) -> Atom:
    """A ground fluent expression of UP as an Atom."""
    return Atom(node.fluent().name, tuple(arg.object().name for arg in node.args))


def true_atoms(problem: Problem) -> State:
    """The atoms the initial state of `problem` makes true."""
    return frozenset(
        atom_of(node)
        for node, value in problem.explicit_initial_values.items()
        if node.fluent().type.is_bool_type() and value.is_true()
    )


def fact_error(problem: Problem, atom: Atom) -> str | None:
    """Why `atom` cannot be a fact of `problem` (unknown predicate or object, wrong arity or
    type), or None when it can."""
    if (
        not problem.has_fluent(atom.predicate)
        or not problem.fluent(atom.predicate).type.is_bool_type()
    ):
        return f"no predicate {atom.predicate} in the domain"
    signature = problem.fluent(atom.predicate).signature
    if len(signature) != len(atom.args):
        return f"{atom.predicate} takes {len(signature)} arguments, got {len(atom.args)}"
    for name, slot in zip(atom.args, signature, strict=True):
        if not problem.has_object(name):
            return f"no object {name} in the problem"
        kind = problem.object(name).type
        if not (kind == slot.type or kind.is_subtype(slot.type)):
            return f"{name} is a {_name(kind)}, but {atom.predicate} takes a {_name(slot.type)}"
    return None


def expression(problem: Problem, atom: Atom) -> FNode:
    """The ground fluent expression of `atom`; InputError when `problem` has no such fact."""
    reason = fact_error(problem, atom)
    if reason is not None:
        raise InputError(f"{atom} is not a fact of this problem: {reason}", Location("<facts>"))
    objects = [problem.object(name) for name in atom.args]
    return problem.fluent(atom.predicate)(*objects)


def with_state(problem: Problem, state: Iterable[Atom]) -> Problem:
    """A copy of `problem` whose initial state is `state` (the true atoms; others false)."""
    wanted = sorted(set(state))
    nodes = [expression(problem, atom) for atom in wanted]
    new = problem.clone()
    for node, value in list(new.explicit_initial_values.items()):
        if node.fluent().type.is_bool_type() and value.is_true():
            new.set_initial_value(node, False)
    for node in nodes:
        new.set_initial_value(node, True)
    return new


def forbid(
    problem: Problem,
    action: str,
    args: Sequence[str],
    state: State,
    motionless: Iterable[str] = (),
) -> tuple[Problem, Atom]:
    """A copy of `problem` from `state` in which `action(args)` is refuted; the refuting fact.
    The actions named in `motionless` leave the refutation standing (the module docstring)."""
    up_action = _action(problem, action)
    objects = _arguments(problem, up_action, args)
    new = with_state(problem, state)
    name = refuted_predicate(up_action.name)
    environment = new.environment
    if not new.has_fluent(name):
        from unified_planning.model import Fluent, Parameter

        signature = [Parameter(p.name, p.type, environment) for p in up_action.parameters]
        fluent = Fluent(name, environment.type_manager.BoolType(), signature, environment)
        new.add_fluent(fluent, default_initial_value=False)
        refuted = new.action(up_action.name)
        em = environment.expression_manager
        refuted.add_precondition(em.Not(fluent(*refuted.parameters)))
    ground = new.fluent(name)(*objects)
    keeping = {m.lower() for m in motionless}
    for other in new.actions:
        if other.name.lower() not in keeping:
            other.add_effect(ground, False)
    new.set_initial_value(ground, True)
    return new, atom_of(ground)


def state_after(problem: Problem, prefix: Sequence[GroundAction]) -> State:
    """The state after applying `prefix` from the initial state of `problem`, by UP's
    sequential simulator; InputError naming the step whose conditions do not hold."""
    from unified_planning.engines.sequential_simulator import UPSequentialSimulator
    from unified_planning.model.fluent import get_all_fluent_exp
    from unified_planning.plans import ActionInstance

    simulator = UPSequentialSimulator(problem)
    state = simulator.get_initial_state()
    em = problem.environment.expression_manager
    candidates = {
        node for node, value in problem.explicit_initial_values.items() if value.is_true()
    }
    for index, step in enumerate(prefix):
        up_action = _action(problem, step.name)
        objects = _arguments(problem, up_action, step.args)
        instance = ActionInstance(up_action, tuple(objects))
        following = simulator.apply(state, instance)
        if following is None:
            unsatisfied, _ = simulator.get_unsatisfied_conditions(state, instance)
            why = ", ".join(pddl_of(problem, c) for c in unsatisfied) or "its effects conflict"
            where = Location("<plan>", field=f"prefix[{index}]")
            raise InputError(f"step {index + 1}, {step}, is not applicable: {why}", where)
        binding = {
            em.ParameterExp(p): em.ObjectExp(o)
            for p, o in zip(up_action.parameters, objects, strict=True)
        }
        for effect in up_action.effects:
            if effect.is_forall():
                candidates.update(get_all_fluent_exp(problem, effect.fluent.fluent()))
            else:
                candidates.add(effect.fluent.substitute(binding))
        state = following
    return frozenset(
        atom_of(node)
        for node in candidates
        if node.fluent().type.is_bool_type() and state.get_value(node).is_true()
    )


def is_goal(problem: Problem, state: State) -> bool:
    """Whether `state` satisfies the goals of `problem`."""
    from unified_planning.engines.sequential_simulator import UPSequentialSimulator

    simulator = UPSequentialSimulator(with_state(problem, state))
    return bool(simulator.is_goal(simulator.get_initial_state()))


def pddl_of(problem: Problem, node: FNode) -> str:
    """An expression of `problem` as PDDL text."""
    from unified_planning.io.pddl_writer import ConverterToPDDLString

    converter = ConverterToPDDLString(problem.environment, lambda item: item.name)
    return str(converter.convert(node))


def _action(problem: Problem, name: str):
    if not problem.has_action(name.lower()):
        raise UnknownNameError("action", name, [a.name for a in problem.actions])
    return problem.action(name.lower())


def _arguments(problem: Problem, action, args: Sequence[str]) -> list[Object]:
    if len(args) != len(action.parameters):
        message = f"{action.name} takes {len(action.parameters)} arguments, got {len(args)}"
        raise InputError(message, Location("<plan>"))
    objects = []
    for name, parameter in zip(args, action.parameters, strict=True):
        if not problem.has_object(name.lower()):
            raise UnknownNameError("object", name, [o.name for o in problem.all_objects])
        obj = problem.object(name.lower())
        if not (obj.type == parameter.type or obj.type.is_subtype(parameter.type)):
            message = f"{name} is a {_name(obj.type)}; ?{parameter.name} of {action.name} is a "
            raise InputError(message + _name(parameter.type), Location("<plan>"))
        objects.append(obj)
    return objects


def _name(kind: object) -> str:
    return str(getattr(kind, "name", kind))
