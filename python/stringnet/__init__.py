"""stringnet: a Box2D physics sandbox for multi-swarm StringNet herding (docs/python.md).

load_scenario, Simulation, ScenarioError and run come from the compiled extension _stringnet;
load_run (stringnet.runs) reads a run folder; stringnet.env holds the Gymnasium-style envs.
"""
from ._stringnet import (  # noqa: F401
    PHASES,
    Scenario,
    ScenarioError,
    Simulation,
    load_scenario,
    render_available,
    run,
)
from .runs import load_run  # noqa: F401

__all__ = ["PHASES", "Scenario", "ScenarioError", "Simulation", "load_scenario", "load_run", "run",
           "render_available"]
