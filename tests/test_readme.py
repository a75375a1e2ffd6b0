"""The README's key/default tables say what the composed configs say (a default changed in conf/ must change
the manual too). Literal defaults are compared (numbers, null, true/false, names, lists); prose is skipped."""

from __future__ import annotations

import re
from pathlib import Path

import pytest
import yaml
from hydra import compose, initialize_config_module
from hydra.core.global_hydra import GlobalHydra
from omegaconf import OmegaConf

REPO = Path(__file__).resolve().parents[1]
README = (REPO / "README.md").read_text()
# section heading (start) -> the primary configs its tables describe
SECTIONS = {
    "## `spikevla convert`": ["convert"],
    "## `spikevla train-policy`": ["train_policy", "eval_go2"],
    "## `spikevla eval embedded": ["eval_vln"],
    "## Configuration": ["convert", "train_policy", "eval_go2", "eval_vln"],
}
STAGE_CONFIG = {"convert": "convert", "train-policy": "train_policy", "eval go2": "eval_go2",
                "eval embedded|r2r|rxr": "eval_vln"}  # fmt: skip
GROUPS = {"model", "data", "policy", "env", "agent", "backend", "energy", "benchmark", "snn", "train"}
SKIP = ("hydra.", "debug", "experiment")  # Hydra's own keys and groups without a node in the job config
LITERAL = re.compile(r"-?\d+(\.\d+)?(e-?\d+)?|null|true|false|\[[^\]]*\]|\{\}|[A-Za-z_][\w./\-]*")


def _configs() -> dict:
    out = {}
    for name in set(STAGE_CONFIG.values()):
        GlobalHydra.instance().clear()
        with initialize_config_module("spikevla_cli.conf", version_base="1.3"):
            out[name] = OmegaConf.to_container(compose(name), resolve=False)
    GlobalHydra.instance().clear()
    return out


CONFIGS = _configs()


def _tables(section: str) -> list[list[list[str]]]:
    """The markdown tables of a README section: each a list of rows (header first), each a list of cells."""
    start = README.index(section)
    end = README.find("\n## ", start + 1)
    tables, current = [], None
    for line in README[start : end if end > 0 else None].splitlines():
        if not line.startswith("|"):
            current = None
            continue
        if line.startswith("|---"):
            continue
        if current is None:
            current = []
            tables.append(current)
        current.append([c.strip() for c in re.split(r"(?<!\\)\|", line.strip("|"))])
    return tables


def _value(cfg: dict, key: str):
    node = cfg
    for part in key.split("."):
        if not isinstance(node, dict) or part not in node:
            raise KeyError(key)
        node = node[part]
    if key in GROUPS and isinstance(node, dict):
        return node.get("name")
    return node


def _literal(text: str):
    """(value, True) for a literal default (``8.0``, ``null (all)``, `` `[1,2]` ``, `` `per_channel` ``), else (None, False)."""
    text = re.sub(r"\s*\(.*?\)", "", text.replace("`", "")).strip()
    if not LITERAL.fullmatch(text):
        return None, False
    return yaml.safe_load(text), True


def _rows(section: str) -> list[tuple[str, str]]:
    """(key, default text) of every `| key | default | meaning |` table of the section."""
    out = []
    for table in _tables(section):
        if table[0][:2] != ["key", "default"]:
            continue
        for row in table[1:]:
            keys = re.findall(r"`([^`]+)`", row[0])
            defaults = [d.strip() for d in re.split(r",\s*(?![^\[]*\])", row[1])]
            if len(defaults) != len(keys):
                defaults = [row[1]] * len(keys) if len(keys) == 1 else [None] * len(keys)
            out += [(k, d) for k, d in zip(keys, defaults, strict=True) if d is not None]
    return out


@pytest.mark.parametrize("section", list(SECTIONS))
def test_readme_defaults_match_the_configs(section: str) -> None:
    checked, wrong = 0, []
    for key, default in _rows(section):
        if key.startswith(SKIP):
            continue
        found = [c for c in SECTIONS[section] if _has(CONFIGS[c], key)]
        assert found, f"README documents `{key}`, which no config of {SECTIONS[section]} has"
        value, literal = _literal(default)
        if not literal:
            continue
        for config in found:
            got = _value(CONFIGS[config], key)
            checked += 1
            if got != value and not (isinstance(got, float) and value == got):
                wrong.append(f"{key}: README {default!r}, conf/{config}.yaml {got!r}")
    assert not wrong, wrong
    assert checked >= 3, f"no default of {section} was checked: the table format changed?"


def _has(cfg: dict, key: str) -> bool:
    try:
        _value(cfg, key)
        return True
    except KeyError:
        return False


def test_per_stage_seed_and_device_table() -> None:
    (table,) = [t for t in _tables("## Configuration") if t[0][:3] == ["stage", "`seed`", "`device`"]]
    rows = {r[0].strip("`").replace("\\|", "|"): (int(r[1]), r[2].strip("`")) for r in table[1:]}
    assert set(rows) == set(STAGE_CONFIG), rows
    for stage, (seed, device) in rows.items():
        cfg = CONFIGS[STAGE_CONFIG[stage]]
        assert (cfg["seed"], cfg["device"]) == (seed, device), stage
