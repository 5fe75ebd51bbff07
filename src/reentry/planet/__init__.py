"""Planet model: Earth constants, gravity, and coordinates on a spherical planet."""

from reentry.planet.coordinates import (
    destination,
    downrange_crossrange,
    ecef_to_spherical,
    enu_to_ecef_matrix,
    great_circle_distance,
    initial_heading,
    spherical_to_ecef,
    velocity_from_ecef,
    velocity_to_ecef,
)
from reentry.planet.earth import (
    EARTH,
    EARTH_SPHERICAL,
    Planet,
    glide_gravity,
    gravity_ecef,
    gravity_spherical,
)

__all__ = [
    "EARTH",
    "EARTH_SPHERICAL",
    "Planet",
    "destination",
    "downrange_crossrange",
    "ecef_to_spherical",
    "enu_to_ecef_matrix",
    "glide_gravity",
    "gravity_ecef",
    "gravity_spherical",
    "great_circle_distance",
    "initial_heading",
    "spherical_to_ecef",
    "velocity_from_ecef",
    "velocity_to_ecef",
]
