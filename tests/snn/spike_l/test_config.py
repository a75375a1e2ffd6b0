"""conf/spike_l/default.yaml is a valid SpikeLConfig and documents every key."""

from pathlib import Path

import yaml

from spikevla_cli.snn.spike_l import SpikeLConfig

CONF = Path(__file__).resolve().parents[3] / "conf" / "spike_l" / "default.yaml"


def test_default_yaml_builds_the_default_config():
    text = CONF.read_text()
    assert text.startswith("# ")
    data = yaml.safe_load(text)
    cfg = SpikeLConfig.from_mapping(data)
    assert cfg.to_dict() == SpikeLConfig().to_dict()  # the yaml and the dataclass defaults agree
    for key in ("timesteps", "merge_window", "salient_fraction", "second_order", "alpha", "beta"):
        assert key in data
