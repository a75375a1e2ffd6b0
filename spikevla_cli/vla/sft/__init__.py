"""``spikevla finetune``: SFT samples (oracle and DAgger rollouts cached on disk, VLN-CE annotations), datasets and the Trainer."""
