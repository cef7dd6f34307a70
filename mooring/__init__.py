"""Mooring-line statics: the Kim nonlinear FEM, linear springs and the closed-form catenary."""
from .types import GRAVITY, ConvergenceError, LineSolution, LineType, MooringInputError, Seabed
from .spring import SpringLine

__all__ = ["GRAVITY", "ConvergenceError", "LineSolution", "LineType", "MooringInputError", "Seabed",
           "SpringLine"]
