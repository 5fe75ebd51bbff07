"""Names of the heating and conduction models, defined once (the case-file schema validates against them)."""

from __future__ import annotations

#: stagnation-point correlations by their authors' names
STAGNATION_CORRELATIONS = ("tauber", "sutton_graves", "fay_riddell")

#: earlier names still accepted: "003" is Tauber's form as seed 003 eq. (4.3) writes it
CORRELATION_ALIASES = {"003": "tauber"}

#: time schemes of the in-depth conduction
CONDUCTION_SCHEMES = ("backward_euler", "crank_nicolson")

#: outer-wall models of the TPS march: 003 eq. 4.1's energy balance, 000 §3.5's radiative equilibrium
WALL_MODELS = ("energy_balance", "radiative_equilibrium")
