# MLflow tracking shared by every stage; e.g. `spikevla convert tracking.uri=http://mlflow-host:5000`.
# The embedded default is a local sqlite store (relative to the working directory) unless the standard
# MLFLOW_TRACKING_URI environment variable says otherwise. Artifacts of a sqlite store go to mlartifacts/ beside it.
uri: ${oc.env:MLFLOW_TRACKING_URI,sqlite:///mlruns.db}
experiment: spikevla          # each primary config names its own (spikevla-convert, ...)
run_name: null                # null: MLflow picks a name
artifact_location: null       # null: beside the sqlite file, or the server's default
connect_timeout_s: 5          # an unreachable server fails within this, before any compute
http_retries: 2               # MLflow's default is 7 with back-off (minutes); keep failures quick
tags: {}                      # extra run tags, logged as spikevla.<key>
