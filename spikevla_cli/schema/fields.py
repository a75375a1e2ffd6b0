"""Value types the stage schemas are written in: strict numbers (no "5" for 5, no 1.5 for an int, no true
for a number), finite floats, positive sizes, fractions, ranges, names.

Every field of a schema has the default ``None``, which pydantic does not validate: a key a branch removed or
renamed is not an error here (the stage reports it); a key that is present must have the declared type.
"""

from __future__ import annotations

import re
from typing import Annotated, Any

from pydantic import AfterValidator, BaseModel, BeforeValidator, ConfigDict, Field, Strict, model_validator


class KeyedError(ValueError):
    """A cross-key rule's failure that names the key at fault (``model.config.patch_size``, not ``model.config``)."""

    def __init__(self, key: str, message: str) -> None:
        super().__init__(message)
        self.key = key


class Section(BaseModel):
    """A config group or mapping: unknown keys pass (other branches add keys), known keys are typed."""

    model_config = ConfigDict(extra="allow", allow_inf_nan=False, populate_by_name=True)


Int = Annotated[int, Strict()]
PosInt = Annotated[int, Strict(), Field(gt=0)]
NonNegInt = Annotated[int, Strict(), Field(ge=0)]
Float = Annotated[float, Strict(), Field(allow_inf_nan=False)]  # an int is accepted for a float
PosFloat = Annotated[float, Strict(), Field(gt=0, allow_inf_nan=False)]
NonNegFloat = Annotated[float, Strict(), Field(ge=0, allow_inf_nan=False)]
Fraction = Annotated[float, Strict(), Field(gt=0, le=1, allow_inf_nan=False)]  # (0, 1]
Prob = Annotated[float, Strict(), Field(ge=0, le=1, allow_inf_nan=False)]  # [0, 1]
Bool = Annotated[bool, Strict()]


class TransformerSizes(Section):
    """The sizes every transformers config has (SiglipVisionConfig, LlamaConfig): positive, and the width must
    split evenly over the attention heads."""

    hidden_size: PosInt = None
    intermediate_size: PosInt = None
    num_hidden_layers: PosInt = None
    num_attention_heads: PosInt = None

    @model_validator(mode="after")
    def _heads_divide_width(self) -> TransformerSizes:
        heads = self.num_attention_heads
        if self.hidden_size and heads and self.hidden_size % heads:
            raise KeyedError("hidden_size", f"not divisible by num_attention_heads={heads}")
        return self


def _name(v: Any) -> Any:
    """Hydra parses ``tracking.experiment=2024`` as an int: names accept numbers and keep them as text."""
    return str(v) if isinstance(v, (int, float)) and not isinstance(v, bool) else v


Name = Annotated[str, BeforeValidator(_name), Strict(), Field(min_length=1)]
Text = Annotated[str, BeforeValidator(_name), Strict()]  # may be empty


def _ordered(v: list[float]) -> list[float]:
    if v[0] > v[1]:
        raise ValueError(f"expected [low, high] with low <= high, got low {v[0]} > high {v[1]}")
    return v


Range = Annotated[list[Float], Field(min_length=2, max_length=2), AfterValidator(_ordered)]
PosRange = Annotated[list[PosFloat], Field(min_length=2, max_length=2), AfterValidator(_ordered)]
NonNegRange = Annotated[list[NonNegFloat], Field(min_length=2, max_length=2), AfterValidator(_ordered)]
Dims = Annotated[list[PosInt], Field(min_length=1)]  # hidden layer sizes


def _device(v: str) -> str:
    if not re.fullmatch(r"auto|cpu|cuda(:\d+)?", v):
        raise ValueError("expected auto, cpu, cuda or cuda:N")
    return v


Device = Annotated[str, Strict(), AfterValidator(_device)]
