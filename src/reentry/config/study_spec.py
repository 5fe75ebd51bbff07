"""``[study]``: design variables, objectives, constraints and optimizer of a design study."""

from __future__ import annotations

from typing import Literal

from pydantic import Field, model_validator

from reentry.config.base import Bounded, _Model


class DesignVariableSpec(_Model):
    """One design variable of a study: a vehicle or mission parameter between bounds."""

    name: str = Field(
        min_length=1, description="parameter name, e.g. vehicle.nose_radius_m or mission.bank_deg"
    )
    lower: Bounded = Field(description="lower bound (units of the parameter)")
    upper: Bounded = Field(description="upper bound (units of the parameter)")
    initial: Bounded | None = Field(None, description="initial value, within the bounds")

    @model_validator(mode="after")
    def _bounds(self) -> DesignVariableSpec:
        if not self.lower < self.upper:
            raise ValueError(f"lower bound {self.lower} must be below upper bound {self.upper}")
        if self.initial is not None and not self.lower <= self.initial <= self.upper:
            raise ValueError(f"initial value {self.initial} is outside [{self.lower}, {self.upper}]")
        return self


class ObjectiveSpec(_Model):
    """One objective of a study."""

    name: str = Field(min_length=1, description="quantity to optimize, e.g. tps_mass_kg")
    sense: Literal["minimize", "maximize"] = Field("minimize", description="minimize or maximize")


class ConstraintSpec(_Model):
    """One constraint of a study: lower <= quantity <= upper (at least one bound)."""

    name: str = Field(min_length=1, description="constrained quantity, e.g. touchdown_speed_m_s")
    lower: Bounded | None = Field(None, description="lower limit (units of the quantity)")
    upper: Bounded | None = Field(None, description="upper limit (units of the quantity)")

    @model_validator(mode="after")
    def _one_bound(self) -> ConstraintSpec:
        if self.lower is None and self.upper is None:
            raise ValueError("a constraint needs a lower or an upper limit")
        if self.lower is not None and self.upper is not None and self.lower > self.upper:
            raise ValueError(f"lower limit {self.lower} is above upper limit {self.upper}")
        return self


class OptimizerSpec(_Model):
    """Optimizer settings of a study."""

    algorithm: Literal["nsga2", "ga", "collocation"] = Field("nsga2", description="nsga2, ga or collocation")
    population: int = Field(40, ge=2, le=100_000, description="population size, 2..100000")
    generations: int = Field(50, ge=1, le=100_000, description="number of generations, 1..100000")
    seed: int = Field(0, ge=0, le=2**32 - 1, description="random seed, 0..2^32-1")


class StudySpec(_Model):
    """``[study]``: design variables, objectives, constraints and optimizer of a design study.

    Variable, objective and constraint names are checked against the analysis chain by the optimizer
    layer; here they must be unique and well formed.
    """

    name: str = Field(min_length=1, description="study name")
    variables: list[DesignVariableSpec] = Field(
        min_length=1, description="design variables [[study.variables]]"
    )
    objectives: list[ObjectiveSpec] = Field(min_length=1, description="objectives [[study.objectives]]")
    constraints: list[ConstraintSpec] = Field(
        default_factory=list, description="constraints [[study.constraints]]"
    )
    optimizer: OptimizerSpec = OptimizerSpec()

    @model_validator(mode="after")
    def _unique(self) -> StudySpec:
        for what, items in (("variable", self.variables), ("objective", self.objectives)):
            names = [i.name for i in items]
            dup = next((n for n in names if names.count(n) > 1), None)
            if dup is not None:
                raise ValueError(f"{what} {dup!r} appears twice")
        return self
