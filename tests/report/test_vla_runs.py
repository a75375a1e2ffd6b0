"""The ``agent=vla`` contract params -> the variant (spiking modules, T, quantization) and the row label."""

from __future__ import annotations

import pytest

from spikevla_cli.report.runs import Run
from spikevla_cli.report.vla_runs import Variant, method, modules, variant


def _run(**params: str) -> Run:
    return Run("r", "e", "", "FINISHED", 0, {"agent.name": "vla", **params}, {}, {})


@pytest.mark.parametrize(
    "params, expected, label",
    [
        ({"agent.spiking": "False", "agent.modules": "['vision', 'llm']", "agent.timesteps": "16",
          "agent.quant": "None"}, Variant(False, False, None, None), "VLA (ANN)"),
        ({"agent.spiking": "True", "agent.modules": "['llm']", "agent.timesteps": "8"},
         Variant(False, True, 8, None), "SpikeVLA w/o V (T=8)"),
        ({"agent.spiking": "True", "agent.modules": "['vision']", "agent.timesteps": "16"},
         Variant(True, False, 16, None), "SpikeVLA w/o L (T=16)"),
        ({"agent.spiking": "True", "agent.modules": "[vision, language]", "agent.timesteps": "16"},
         Variant(True, True, 16, None), "SpikeVLA (T=16)"),
        ({"agent.spiking": "true", "agent.timesteps": "8"}, Variant(True, True, 8, None), "SpikeVLA (T=8)"),
        ({"agent.spiking": "False", "agent.quant": "int4_gptq", "agent.timesteps": "16"},
         Variant(False, False, None, "int4_gptq"), "VLA (INT4 GPTQ)"),
        ({"agent.spiking": "False", "agent.quant": "null"}, Variant(False, False, None, None), "VLA (ANN)"),
        # older runs: the finer spiking flags and agent.quantization are fallbacks
        ({"agent.spiking.vision": "True", "agent.spiking.language": "False", "agent.spiking.timesteps": "8"},
         Variant(True, False, 8, None), "SpikeVLA w/o L (T=8)"),
        ({"agent.quantization": "int4_rtn"}, Variant(False, False, None, "int4_rtn"), "VLA (INT4 RTN)"),
    ],
)  # fmt: skip
def test_contract_params_give_the_variant_and_label(params: dict, expected: Variant, label: str) -> None:
    run = _run(**params)
    assert variant(run) == expected and method(run) == label


def test_modules_parse_the_logged_list_and_spiking_false_ignores_them() -> None:
    assert modules(_run(**{"agent.modules": "['vision', 'llm']"})) == {"vision", "llm"}
    assert modules(_run(**{"agent.modules": "[llm]"})) == {"llm"} and modules(_run()) == {"vision", "llm"}
    assert variant(
        _run(**{"agent.spiking": "False", "agent.modules": "['llm']"})
    ).ann  # T, modules only when spiking
    shuffled = _run(**{"agent.spiking": "False", "agent.instructions": "shuffled"})
    assert method(shuffled) == "VLA (ANN, shuffled instructions)"
    assert method(_run(**{"agent.spiking": "True", "agent.timesteps": "8", "agent.instructions": "shuffled"})) == (
        "SpikeVLA (T=8, shuffled instructions)")  # fmt: skip
