"""The one way a plan is made: `api.plan`, `planc --solve` and `--solver all` all call
`solve` with a loaded scene, a `PlanOptions` and the solver it named.

1. `options.resolve(scene, solver)`: the encoding and the strategy, once;
2. the presolve (a start or goal in a zone: unsat; a clear direct path or one detour:
   sat), unless `presolve` is off;
3. the strategy: `full` (the whole formula, one solve), `lazy` (obstacles join the
   formula as candidate paths hit them), or with `minimize` a search of decisions, on one
   incremental solver where it can refine, else by fresh solves;
4. on unsat, `explain`; on sat, `smooth`;
5. the times: compile and solve of every solve summed, `total` the whole call.
"""

from __future__ import annotations

from ..errors import SolverError
from ..scene.model import Scene
from ..solvers.base import Adapter, Job
from .options import PlanOptions, Resolved
from .runner import Result, presolved, run, run_all
from .timings import Timings


def solve(
    scene: Scene, options: PlanOptions, adapter: Adapter | None, started: float | None = None
) -> Result:
    """Plan a path for `scene` with `adapter` (None: every installed solver, compared),
    check it, and report how it was found (see the module doc).  A scene with robots is
    planned by `fleet.solve_fleet`."""
    if scene.robots:
        from .fleet import solve_fleet

        result = solve_fleet(scene, options, adapter, started)
        if options.explain and result.status == "unsat" and result.presolve is None and adapter is not None:
            from .fleet_explain import explained

            asked = result.scene or scene  # the scene as solved: `--max-makespan` in it
            result = explained(result, asked, adapter, options.timeout)
        return result
    if scene.poses:
        from .turning import solve_turning

        result = solve_turning(scene, options, adapter, started)
        if options.explain and result.status == "unsat" and adapter is not None:
            from .turning_explain import explained as turning_explained

            result = turning_explained(result, scene, adapter, options)
        return result
    timings = Timings(started)
    plan = options.resolve(scene, adapter)
    if adapter is None:
        # every solver is asked: the presolve only answers a blocked start or goal
        result = run_all(scene, list(plan.solvers), options.timeout, plan.encode, plan.presolve)
    elif plan.minimize_mode is not None:
        result = _minimized(scene, options, adapter, plan)
    else:
        result = _decided(scene, options, adapter, plan)
    if result.presolve is None and (plan.strategy is not None or adapter is None):
        result = result._replace(encoding=plan.encoding)  # what the solvers were given
    if plan.chosen is not None and result.strategy is not None:
        result = result._replace(chosen=plan.chosen)
    if options.explain and result.status == "unsat" and adapter is not None:
        result = _explained(result, scene, adapter, options, plan)
    if options.smooth and result.path is not None:
        from .smooth import smooth

        result = result._replace(smooth=smooth(scene, result.path))
    if result.status == "unsat" and result.presolve is None and adapter is not None and adapter.foreign:
        from .runner import confirmed_unsat

        result = confirmed_unsat(result, scene, options.timeout)  # an outside solver's word, checked
    result = result._replace(domain=scene.domain, scene=scene)
    return result.timed(total=timings.since())


def _decided(scene: Scene, options: PlanOptions, adapter: Adapter, plan: Resolved) -> Result:
    """One answer at the scene's N: the presolve's, else the strategy's."""
    answered = presolved(scene, adapter, direct=True) if plan.presolve else None
    if answered is not None:
        return answered
    if plan.strategy == "lazy":
        from .lazy import solve_lazy

        assert plan.form is not None  # resolve refuses lazy without one
        return solve_lazy(scene, plan.form, options.timeout, options=plan.encode)
    result = run(scene, adapter, Job(scene, plan.encode), options.timeout, presolve=False)
    return result._replace(strategy=plan.strategy)


def _minimized(scene: Scene, options: PlanOptions, adapter: Adapter, plan: Resolved) -> Result:
    """The optimum for `options.minimize`, by one incremental solver where it can refine
    (with the lazy strategy, its obstacles loaded as paths hit them), else by fresh solves
    (each after the presolve's blocked check); the times of every solve summed."""
    from .decider import Decider
    from .optimize import minimize as minimize_goals

    spent = Timings()

    def counted(result: Result) -> Result:
        spent.add(result.times)
        return result

    def fresh(variant: Scene) -> Result:
        return counted(run(variant, adapter, Job(variant, plan.encode), options.timeout))

    if plan.minimize_mode == "fresh":
        result = minimize_goals(scene, list(options.minimize), fresh)
        loaded = None
    else:
        assert plan.form is not None  # resolve says "incremental" only with one
        lazy = plan.strategy == "lazy"
        with Decider(scene, options.minimize, plan.form, options.timeout, lazy, plan.encode) as decider:
            spent.add({"compile": decider.job.compile_seconds})  # the base formula, built once
            result = minimize_goals(scene, list(options.minimize), lambda variant: counted(decider(variant)))
        loaded = decider.loader.report(decider.rounds) if decider.loader else None
    report = result.minimize
    if report is not None:
        report = report._replace(seconds=round(spent.since(), 6), mode=plan.minimize_mode)
    return result.timed(**spent.seconds)._replace(minimize=report, strategy=plan.strategy, lazy=loaded)


def _explained(
    result: Result, scene: Scene, adapter: Adapter, options: PlanOptions, plan: Resolved
) -> Result:
    """An unsat result with `blocking` and `explain` (see `planner.explain`)."""
    from .explain import explain

    timings = Timings()
    # not from a lazy solve's active set (`result.support`): grown afresh by hits alone, the
    # sets came 1.5-2.0x sooner, and smaller on two scenes of three (benchmarks/records/explain.md)
    with timings.lap("explain"):
        found = explain(scene, adapter, form=plan.form, timeout=options.timeout, options=plan.encode)
    if found is None:
        raise SolverError(
            f"{result.solver} found no path, but a search for why found one that clears every obstacle"
        )
    blocking, explained = found
    return result._replace(blocking=blocking, explain=explained).timed(**timings.seconds)
