"""Keys every stage shares (``seed``, ``device``, ``tracking``, ``energy``) and the base class of a stage schema."""

from __future__ import annotations

from typing import Annotated
from urllib.parse import urlparse

from pydantic import AfterValidator, Field

from spikevla_cli.schema.fields import Device, Int, Name, NonNegInt, PosFloat, PosInt, Section, Text

# MLflow tracking URI schemes (mlflow.tracking._tracking_service.utils: file store, sqlalchemy dialects with an
# optional +driver, REST servers, Databricks). A bare path (no scheme) is a file store.
URI_SCHEMES = (
    "",
    "file",
    "sqlite",
    "postgresql",
    "mysql",
    "mssql",
    "http",
    "https",
    "databricks",
    "databricks-uc",
    "uc",
)


def _uri(v: str) -> str:
    scheme = urlparse(v).scheme.split("+")[0]
    if len(scheme) == 1:  # a Windows drive letter, C:\...
        scheme = ""
    if scheme not in URI_SCHEMES:
        raise ValueError(
            f"unsupported scheme '{scheme}://' (use sqlite:///file.db, http://host:5000 or a path)"
        )
    return v


class Tracking(Section):
    uri: Annotated[Name, AfterValidator(_uri)] = None
    experiment: Name = None
    run_name: Name | None = None
    artifact_location: Name | None = None
    connect_timeout_s: PosFloat = None
    http_retries: NonNegInt = None
    tags: dict[str, Text | int | float | bool] = None


class Energy(Section):
    name: Name = None
    e_mac_pj: PosFloat = None
    e_ac_pj: PosFloat = None
    mac_bits: Annotated[list[PosInt], Field(min_length=2, max_length=2)] = None
    ac_bits: Annotated[list[PosInt], Field(min_length=2, max_length=2)] = None


class StageConfig(Section):
    """Base schema of a stage's composed config; a stage schema subclasses it and adds its groups."""

    seed: Int = None
    device: Device = None
    tracking: Tracking = None
    energy: Energy = None
    optimized_metric: Name | None = None
