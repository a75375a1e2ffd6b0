# Hydra settings shared by every stage: output dirs and the MLflow sweep callback (parent run per `-m`).
# Sweeps on SLURM: `spikevla <stage> -m hydra/launcher=submitit_slurm ...` (extra `launchers`);
# local parallel sweeps: `hydra/launcher=joblib hydra.launcher.n_jobs=2`.
run:
  dir: outputs/${hydra.job.name}/${now:%Y-%m-%d_%H-%M-%S}
sweep:
  dir: multirun/${hydra.job.name}/${now:%Y-%m-%d_%H-%M-%S}
  subdir: ${hydra.job.num}
job:
  chdir: false                # relative paths in configs stay relative to where the command runs
callbacks:
  mlflow_sweep:
    _target_: spikevla_cli.tracking.sweep.MlflowSweepCallback
