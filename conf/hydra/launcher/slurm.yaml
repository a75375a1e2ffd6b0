# SLURM launcher for any stage's sweep: `spikevla <stage> -m hydra/launcher=slurm hydra.launcher.partition=gpu ...`
# Hydra's submitit_slurm plugin (extra `launchers`) with the settings a spikevla job needs; every key below can be
# overridden on the command line or in conf/local/default.yaml. One array job per multirun; the sweep's MLflow parent
# run is created on the submitting node and each job finds it through <sweep dir>/.mlflow_parent_run_id, so the
# sweep dir must be on a file system the nodes share, and tracking.uri should be a shared server
# (`make mlflow-server MLFLOW_HOST=0.0.0.0` on a trusted network), not a sqlite file.
defaults:
  - submitit_slurm
  - _self_

timeout_min: 240          # per job; train-policy checkpoints every train.save_interval, so a resubmit resumes with train.resume
cpus_per_task: 8          # MuJoCo rollout threads (env.nthread) + data loading
gpus_per_node: 1          # convert / finetune / VLA eval at full scale; set 0 for CPU-only stages (train-policy, eval go2)
tasks_per_node: 1
mem_gb: 64                # SigLIP2 so400m + calibration activations at fp32; an 8B VLA in bf16 needs ~32 GB of host RAM to load
nodes: 1
partition: null           # your cluster's partition, e.g. hydra.launcher.partition=gpu
account: null
signal_delay_s: 120       # SLURM sends SIGUSR2 this long before the time limit; submitit then checkpoints/requeues
max_num_timeout: 0        # requeues after a timeout; raise only for stages that resume (train-policy with train.resume)
array_parallelism: 16     # at most this many jobs of the sweep run at once
setup:                    # shell lines run before each job; offline nodes add: export MENAGERIE_ROOT=/path/to/mujoco_menagerie
  - export MUJOCO_GL=egl   # headless GPU rendering (osmesa on CPU-only nodes)
