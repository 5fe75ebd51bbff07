"""Design by optimization (layer 5): ``evaluate`` runs one design through the whole analysis chain; the
study definition, optimizers, recorder and collocation build on it."""

from reentry.mdo.chain import AeroOptions, FlightInputs, GuidanceDesign, Mission, flight_aero, flight_inputs
from reentry.mdo.evaluate import Evaluation, EvaluationOptions, VehicleDesign, build_vehicle, evaluate

__all__ = [
    "AeroOptions",
    "Evaluation",
    "EvaluationOptions",
    "FlightInputs",
    "GuidanceDesign",
    "Mission",
    "VehicleDesign",
    "build_vehicle",
    "evaluate",
    "flight_aero",
    "flight_inputs",
]
