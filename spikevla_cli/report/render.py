"""Markdown and LaTeX renderings of report tables. Empty cells get a footnote letter whose note says why;
the paper's rows come after ours under a rule, each prefixed "paper:" and the block captioned with its source.
"""

from __future__ import annotations

import math
import string
from typing import Any

from spikevla_cli.report.model import Col, Reason, Row, Table

PAPER_PREFIX = "paper: "


def number(v: float, digits: int) -> str:
    """Fixed ``digits`` decimals, or 3 significant digits when that would print a non-zero value as 0."""
    if not math.isfinite(v):
        return str(v)
    if v != 0 and abs(v) < 0.5 * 10**-digits or abs(v) >= 1e7:
        return f"{v:.3g}"
    return f"{v:.{digits}f}"


def _cell(v: Any, col: Col, marks: dict[str, str]) -> str:
    if isinstance(v, Reason):
        marks.setdefault(v.text, string.ascii_lowercase[len(marks) % 26])
        return f"({marks[v.text]})"
    if isinstance(v, bool) or v is None:
        return "–"
    if isinstance(v, (int, float)):
        return number(float(v), col.digits)
    return str(v)


def _rows(table: Table, paper: bool) -> list[Row]:
    return table.rows + (table.paper_rows if paper and table.paper_rows else [])


def markdown(table: Table, paper: bool = True) -> str:
    """GitHub-flavoured markdown: title, the table, footnotes (why a cell is empty), the paper's source."""
    marks: dict[str, str] = {}
    head = [table.row_header, *(c.header for c in table.columns)]
    lines = [f"### {table.title}", "", "| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for row in _rows(table, paper):
        label = (PAPER_PREFIX + row.label) if row.paper else row.label
        cells = [_cell(row.cells.get(c.key), c, marks) for c in table.columns]
        lines.append("| " + " | ".join([f"**{label}**" if not row.paper else f"*{label}*", *cells]) + " |")
    lines.append("")
    for text, mark in marks.items():
        lines.append(f"({mark}) {text}  ")
    if paper and table.paper_rows:
        lines.append(f"*paper:* rows are published numbers, not ours: {table.paper_source}.  ")
    for note in table.notes:
        lines.append(note + "  ")
    return "\n".join(lines).rstrip() + "\n"


_TEX_ESCAPE = {
    "&": r"\&",
    "%": r"\%",
    "_": r"\_",
    "#": r"\#",
    "$": r"\$",
    "{": r"\{",
    "}": r"\}",
    "µ": r"\textmu ",
    # non-ASCII text that reaches a cell or note: the LaTeX spelling (pdflatex has no glyph mapping for some)
    "–": "--",
    "—": "---",
    "≤": r"$\le$",
    "≥": r"$\ge$",
    "×": r"$\times$",
    "→": r"$\to$",
    "↑": r"$\uparrow$",
    "↓": r"$\downarrow$",
    "≈": r"$\approx$",
    "°": r"\textdegree{}",
}


def tex_escape(text: str) -> str:
    return "".join(_TEX_ESCAPE.get(ch, ch) for ch in str(text))


def _groups(cols: list[Col]) -> list[tuple[str, int]]:
    out: list[tuple[str, int]] = []
    for c in cols:
        if out and out[-1][0] == c.group:
            out[-1] = (c.group, out[-1][1] + 1)
        else:
            out.append((c.group, 1))
    return out


def latex(table: Table, paper: bool = True) -> str:
    """A ``table`` float in the paper's style (booktabs, spanning group headers, footnotes as tablenotes)."""
    marks: dict[str, str] = {}
    n = len(table.columns)
    spec = "l" + "c" * n
    lines = [r"\begin{table}[t]", r"\centering", rf"\caption{{{tex_escape(table.title)}}}",
             rf"\label{{{table.key.replace('_', '-')}}}", r"\resizebox{\linewidth}{!}{", rf"\begin{{tabular}}{{{spec}}}",
             r"\toprule"]  # fmt: skip
    groups = _groups(table.columns)
    if any(g for g, _ in groups):
        heads = [""] + [rf"\multicolumn{{{k}}}{{c}}{{{tex_escape(g)}}}" for g, k in groups]
        lines.append(" & ".join(heads) + r" \\")
    lines.append(" & ".join([tex_escape(table.row_header), *(c.tex for c in table.columns)]) + r" \\")
    lines.append(r"\midrule")
    for i, row in enumerate(_rows(table, paper)):
        if row.paper and (i == 0 or not _rows(table, paper)[i - 1].paper):
            lines.append(r"\midrule")
            lines.append(
                rf"\multicolumn{{{n + 1}}}{{l}}{{\emph{{paper (published): {tex_escape(table.paper_source)}}}}} \\"
            )
        cells = [tex_escape(_cell(row.cells.get(c.key), c, marks)) for c in table.columns]
        label = tex_escape((PAPER_PREFIX + row.label) if row.paper else row.label)
        lines.append(" & ".join([label, *cells]) + r" \\")
    lines += [r"\bottomrule", r"\end{tabular}}"]
    notes = [f"({m}) {tex_escape(t)}" for t, m in marks.items()] + [tex_escape(x) for x in table.notes]
    if notes:
        lines.append(r"\par\smallskip{\footnotesize " + r"\\ ".join(notes) + "}")
    lines.append(r"\end{table}")
    return "\n".join(lines) + "\n"


def tex_document(body: list[str], title: str) -> str:
    """A standalone document around the tables and figures (compiles with pdflatex + booktabs, graphicx)."""
    head = [r"\documentclass{article}", r"\usepackage[margin=2cm]{geometry}", r"\usepackage{booktabs}",
            r"\usepackage{graphicx}", r"\usepackage{textcomp}", r"\begin{document}",
            rf"\section*{{{tex_escape(title)}}}"]  # fmt: skip
    return "\n".join(head + body + [r"\end{document}"]) + "\n"


def figure_tex(path: str, caption: str) -> str:
    return "\n".join([r"\begin{figure}[h]", r"\centering", rf"\includegraphics[width=0.9\linewidth]{{{path}}}",
                      rf"\caption{{{tex_escape(caption)}}}", r"\end{figure}"])  # fmt: skip
