"""Moored floating cranes in Exudyn (Bae et al., JMSE 2021, 9, 344: Sections 3.1, 3.3, 5).

The only package of the project that imports exudyn (in the modules behind :mod:`cranes.model`); no
Exudyn type leaks out of it. Modules:

- :mod:`cranes.scenario`: frozen dataclasses describing a scenario (Hull, Member, Barge, MooringLine,
  Tower, Wire, SolverSettings, Scenario);
- :mod:`cranes.schedule`: prescribed control inputs (smooth steps between knots);
- :mod:`cranes.hydro`: pure functions: restoring coefficients, Morrish KB, flat-plate added mass;
- :mod:`cranes.data`: the paper's scenarios from ``validation/data/*.toml``;
- :mod:`cranes.model`: the public face of the Exudyn model (:func:`build` -> :class:`Model`), built from
  :mod:`cranes.assembly` (bodies, joints, tower: the shared :class:`~cranes.assembly.Assembly`), the
  load providers of :mod:`cranes.loads` (:mod:`cranes.hydrostatic_load`, :mod:`cranes.mooring_coupling`,
  :mod:`cranes.wires`), :mod:`cranes.statics` (equilibrium, linearisation) and :mod:`cranes.timeloop`
  (stepping, recording, checkpoints);
- :mod:`cranes.results`: the :class:`Results` value with CSV / NPZ export.

Example::

    import cranes
    scenario = cranes.load_scenario("moored_1200")     # or "moored_2000", "uprighting"
    model = cranes.build(scenario)
    eq = model.equilibrium()                            # static equilibrium, becomes the initial state
    eq.fairlead_tension                                 # N, one per line
    model.natural_periods()                             # s, linearised at the equilibrium
    model.displace("crane_1200", heave=0.01)            # free-decay start
    res = model.simulate(20.0, 0.01)                    # generalized-alpha; records every 0.1 s
    res.body_motion("crane_1200")[:, 2]                 # heave history, m
    res.to_csv("out/")
"""
from .errors import (CraneInputError, CraneWarning, EquilibriumError, ResultsFileError, SimulationError,
                     SimulationInterrupted)
from .schedule import Schedule
from .scenario import (Barge, Hull, Hydrodynamics, Member, MoorDynDeck, MooringLine, Scenario, SolverSettings, Tower,
                       Wire, DOF_NAMES)
from .results import Results
from .model import BargeHydrostatics, Equilibrium, Model, build
from .data import (advance_schedules, example_path, load_scenario, scenario_names, with_elements, with_line_options,
                   without_damping)
from .scenario_file import ScenarioFileError, dump_scenario_file, load_scenario_document, load_scenario_file

__all__ = ["CraneInputError", "CraneWarning", "EquilibriumError", "SimulationError", "SimulationInterrupted",
           "ResultsFileError", "Schedule", "Barge", "Hull", "Hydrodynamics", "Member",
           "MooringLine", "MoorDynDeck", "Scenario", "SolverSettings", "Tower", "Wire", "DOF_NAMES", "Results",
           "BargeHydrostatics", "Equilibrium", "Model", "build", "load_scenario", "scenario_names", "with_elements", "with_line_options", "advance_schedules", "without_damping",
           "example_path",
           "ScenarioFileError", "dump_scenario_file", "load_scenario_document", "load_scenario_file"]
