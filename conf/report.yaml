# Primary config of `spikevla report` (MLflow runs of tracking.uri -> report.md / report.tex + plots, itself a run).
defaults:
  - tracking: default
  - energy: paper
  - hydra: default
  - _self_               # after the groups so tracking.experiment below wins over tracking/default
  - experiment: null
  - debug: null
  - optional local: default

seed: 0
device: cpu
report:
  experiments: null      # null: every experiment of the store but the report's own; or e.g. [spikevla-convert, spikevla-eval-vln]
  parent_run: null       # a run id: only its descendants (a sweep's parent run, your own parent run)
  tag: null              # key:value: only runs tagged spikevla.<key>=value (tracking.tags.<key>=value); a dotted key is literal
  status: [FINISHED]     # FAILED / KILLED runs never fill a cell unless listed here
  paper_values: on       # on|off: the paper's published numbers beside ours, labelled "paper:"
  formats: [md, tex]     # report.md, report.tex
  out: null              # directory for report.md/.tex + plots; null: the run's output dir (hydra.run.dir)
  main: table1_embedded  # the table printed at the end (any table id in report.md)
  plots: true
  trajectories: 4        # trajectory images copied from eval runs' artifacts (0: none)
  max_runs: 5000         # MLflow search limit
hydra:
  job:
    name: report
tracking:
  experiment: spikevla-report
