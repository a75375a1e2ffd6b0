"""Runs logged into a real (sqlite) MLflow store the way the stages log them: params flattened from the config,
the ``spikevla.*`` tags, metrics with steps. The report tests read them back through MLflow like any store."""

from __future__ import annotations

import re
from collections.abc import Mapping

from mlflow.entities import Metric, Param
from mlflow.tracking import MlflowClient


def log_run(
    client: MlflowClient,
    experiment: str,
    stage: str,
    params: Mapping[str, object],
    metrics: Mapping[str, float | Mapping[int, float]] = (),
    tags: Mapping[str, str] | None = None,
    status: str = "FINISHED",
    parent: str | None = None,
) -> str:
    """Create one finished run; a metric given as ``{step: value}`` becomes a history. Returns the run id."""
    exp = client.get_experiment_by_name(experiment)
    exp_id = exp.experiment_id if exp else client.create_experiment(experiment)
    all_tags = {"spikevla.stage": stage, **(tags or {})}
    if parent:
        all_tags["mlflow.parentRunId"] = parent
    run = client.create_run(exp_id, tags=all_tags)
    rid = run.info.run_id
    rows = []
    for key, value in dict(metrics).items():
        series = value if isinstance(value, Mapping) else {0: value}
        rows += [Metric(key, float(v), 0, int(step)) for step, v in series.items()]
    client.log_batch(rid, metrics=rows, params=[Param(k, str(v)) for k, v in params.items()])
    client.set_terminated(rid, status=status)
    return rid


def vln_params(agent: str, bench: str = "embedded", mode: str = "discrete", **extra: object) -> dict:
    return {"agent.name": agent, "benchmark.name": bench, "backend.mode": mode, "benchmark.split": "val_unseen",
            "benchmark.task.max_steps": 500, **extra}  # fmt: skip


NAV = {"ne": 2.0, "os": 0.75, "sr": 0.5, "spl": 0.25, "ndtw": 0.6, "episodes": 4}


_ESCAPED = re.compile(r"\\[&%_#${}\\]")  # \& \% \_ \# \$ \{ \} and \\ (a line break)


def tex_problems(tex: str) -> list[str]:
    """What would stop ``pdflatex`` on a report.tex, checked without a TeX engine (none installs via pip here):
    unbalanced braces or environments, unescaped ``% # _ ^`` outside math, odd ``$``, non-ASCII characters, and
    tabular rows whose cell count differs from the column spec (``\\multicolumn`` spans counted)."""
    problems: list[str] = []
    stack: list[str] = []
    depth = 0
    cols = None
    for no, raw in enumerate(tex.splitlines(), 1):
        line = re.sub(
            r"\\includegraphics(\[[^]]*\])?\{[^}]*\}", "", _ESCAPED.sub("", raw)
        )  # file names may hold _
        if any(ord(ch) > 127 for ch in raw):
            problems.append(f"line {no}: non-ASCII character: {raw}")
        if line.count("$") % 2:
            problems.append(f"line {no}: odd number of $: {raw}")
        text = re.sub(r"\$[^$]*\$", "", line)  # outside math
        if re.search(r"[%#_^]", text):
            problems.append(f"line {no}: unescaped special: {raw}")
        for ch in line:
            depth += {"{": 1, "}": -1}.get(ch, 0)
            if depth < 0:
                problems.append(f"line {no}: unbalanced }}")
                depth = 0
        for kind, env in re.findall(r"\\(begin|end)\{(\w+)\}", line):
            if kind == "begin":
                stack.append(env)
            elif not stack or stack.pop() != env:
                problems.append(f"line {no}: \\end{{{env}}} does not close the open environment")
        if m := re.search(r"\\begin\{tabular\}\{([lcr]+)\}", line):
            cols = len(m.group(1))
        elif cols and raw.endswith(r"\\") and "&" in line:
            spans = sum(int(k) for k in re.findall(r"\\multicolumn\{(\d+)\}", line))
            cells = line.count("&") + 1 - len(re.findall(r"\\multicolumn", line)) + spans
            if cells != cols:
                problems.append(f"line {no}: {cells} cells in a {cols}-column tabular: {raw}")
        if r"\end{tabular}" in line:
            cols = None
    if depth:
        problems.append(f"{depth} unclosed {{")
    problems += [f"\\begin{{{env}}} never closed" for env in stack]
    return problems
