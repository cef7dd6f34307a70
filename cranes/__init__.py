"""Moored floating cranes in Exudyn (Bae et al., JMSE 2021, Sections 3.1, 3.3, 5).

The only package of the project that imports exudyn; no Exudyn type leaks out of it.

>>> import cranes
>>> scenario = cranes.load_scenario("moored_1200")        # validation/data/*.toml
>>> model = cranes.build(scenario)
>>> eq = model.equilibrium()                               # static equilibrium, becomes the initial state
>>> model.displace("crane_1200", heave=0.01)
>>> res = model.simulate(20.0, 0.01)                       # generalized-alpha
>>> res.body_motion("crane_1200")[:, 2]                    # heave history, m
"""
from .errors import CraneInputError, EquilibriumError, SimulationError
from .schedule import Schedule
from .scenario import Barge, Hull, Member, MooringLine, Scenario, SolverSettings, Tower, Wire, DOF_NAMES
from .results import Results
from .model import BargeHydrostatics, Equilibrium, Model, build
from .data import load_scenario, scenario_names

__all__ = ["CraneInputError", "EquilibriumError", "SimulationError", "Schedule", "Barge", "Hull", "Member",
           "MooringLine", "Scenario", "SolverSettings", "Tower", "Wire", "DOF_NAMES", "Results",
           "BargeHydrostatics", "Equilibrium", "Model", "build", "load_scenario", "scenario_names"]
