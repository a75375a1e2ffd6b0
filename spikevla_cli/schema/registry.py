"""Primary config name -> schema class; filled by ``@register("<config>")`` in the schema modules."""

from __future__ import annotations

from collections.abc import Callable

from spikevla_cli.schema.common import StageConfig

SCHEMAS: dict[str, type[StageConfig]] = {}


def register(config: str) -> Callable[[type[StageConfig]], type[StageConfig]]:
    """Class decorator: ``@register("finetune")`` binds a schema to ``conf/finetune.yaml``'s stage."""

    def bind(cls: type[StageConfig]) -> type[StageConfig]:
        if config in SCHEMAS and SCHEMAS[config] is not cls:
            raise ValueError(
                f"a schema for config '{config}' is already registered: {SCHEMAS[config].__name__}"
            )
        SCHEMAS[config] = cls
        return cls

    return bind


def schema_for(config: str) -> type[StageConfig]:
    """The stage's schema; a stage without one gets the shared keys' schema (seed, device, tracking, energy)."""
    return SCHEMAS.get(config, StageConfig)
