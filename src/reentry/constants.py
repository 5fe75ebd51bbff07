"""Physical constants, SI units, each with its source.

The U.S. Standard Atmosphere 1976 (NOAA-S/T 76-1562, Table 2) defines its own values of the gas
constant, Avogadro's number and the Boltzmann constant; they differ from CODATA in the 6th digit and
are kept here under their own names so that the standard is reproduced exactly.
"""

from __future__ import annotations

#: Standard acceleration of gravity [m/s^2] (CGPM 1901; US76 Table 2).
G0 = 9.80665

#: Sutton–Graves stagnation-point heating constant for Earth air, k in q = k sqrt(ρ / R_n) V³
#: [kg^0.5 / m] (Sutton & Graves, NASA TR R-376, 1971).
SUTTON_GRAVES_EARTH = 1.7415e-4

#: Stefan–Boltzmann constant [W/(m^2 K^4)] (CODATA 2018).
STEFAN_BOLTZMANN = 5.670374419e-8

#: Specific heat of air at constant pressure [J/(kg K)] for the enthalpies of the heating correlations
#: (h = c_p T; calorically perfect air, γ = 1.4 with R = 287.05 J/(kg K) gives 1004.7).
CP_AIR = 1004.5

#: Boltzmann constant [J/K] (CODATA 2018, exact).
BOLTZMANN = 1.380649e-23

#: Avogadro constant [1/mol] (CODATA 2018, exact).
AVOGADRO = 6.02214076e23

#: Molar gas constant [J/(mol K)] (CODATA 2018, exact product N_A k).
GAS_CONSTANT = 8.314462618

# --- U.S. Standard Atmosphere 1976, Table 2 (defining constants) -----------------------------------

#: US76 universal gas constant R* [J/(mol K)] (8.31432e3 N m /(kmol K)).
US76_GAS_CONSTANT = 8.31432

#: US76 Avogadro constant [1/mol] (6.022169e26 /kmol).
US76_AVOGADRO = 6.022169e23

#: US76 Boltzmann constant [J/K].
US76_BOLTZMANN = 1.380622e-23

#: US76 sea-level mean molar mass of air M0 [kg/mol] (28.9644 kg/kmol).
US76_MOLAR_MASS_SEA_LEVEL = 28.9644e-3

#: US76 effective Earth radius for geopotential r0 [m].
US76_EARTH_RADIUS = 6_356_766.0

#: US76 ratio of specific heats of air.
US76_GAMMA = 1.4

#: Sutherland constants of US76 eq. (51): beta [kg/(s m K^0.5)] and S [K].
SUTHERLAND_BETA = 1.458e-6
SUTHERLAND_S = 110.4

#: US76 mean effective collision diameter of air molecules sigma [m].
US76_COLLISION_DIAMETER = 3.65e-10

#: Specific gas constant of sea-level air under US76 [J/(kg K)].
AIR_GAS_CONSTANT = US76_GAS_CONSTANT / US76_MOLAR_MASS_SEA_LEVEL
