"""SpikeVLA: the trained VLA with a Spike-V tower and/or a Spike-L LLM (``agent.spiking=true``, ``convert target=vla``)."""
