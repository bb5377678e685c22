"""The front door for a model author: everything a model file imports, in one place.

A model file (anywhere, not inside the package) declares ``MODEL`` and ``derive()``
from these names alone::

    from derive.modeling import ModelSpec, Parameter, TestPoints, feedback_model, tf

    MODEL = ModelSpec(name="my_loop", paper="my notes", title="...", parameters=(...))

    def derive():
        return feedback_model(MODEL, tf([1], ["m", "c", "k"]), tf(["kp"], [1]), "kp", "T")

Declarations (:mod:`derive.symbolic.declarations`), the transfer-function and
state-space front door (:mod:`derive.symbolic.transfer`, python-control's
conventions), the sampled front door (:mod:`derive.symbolic.sampled`: a plant under a digital
controller with zero-order hold and a computation delay) and the Lagrangian toolkit for models derived from energies
(:mod:`derive.symbolic.mechanics`, :mod:`derive.symbolic.charpoly`). See
``examples/`` and ``ARCHITECTURE.md`` (adding a model).
"""
from __future__ import annotations

from .domains import Range
from .symbolic.charpoly import LAMBDA, characteristic_matrix, characteristic_polynomial
from .symbolic.declarations import (
                                    Accuracy,
                                    Certificate,
                                    Constraint,
                                    Derivation,
                                    Formula,
                                    Function,
                                    ModelSpec,
                                    Output,
                                    Parameter,
                                    Printed,
                                    TestPoints,
                                    parameter_symbol,
)
from .symbolic.mechanics import TIME, coordinates, delayed, deviation_equations, lagrange_equations, stationary_motion
from .symbolic.sampled import sampled_model
from .symbolic.transfer import TransferFunction, delay_model, feedback_model, pade, ss, tf

__all__ = ["Accuracy", "Certificate", "Constraint", "Derivation", "Formula", "Function", "LAMBDA", "ModelSpec",
           "Output", "Parameter", "Printed", "Range", "TIME", "TestPoints", "TransferFunction",
           "characteristic_matrix", "characteristic_polynomial", "coordinates", "delay_model", "delayed",
           "deviation_equations", "feedback_model", "lagrange_equations", "pade", "parameter_symbol", "sampled_model",
           "ss",
           "stationary_motion", "tf"]
