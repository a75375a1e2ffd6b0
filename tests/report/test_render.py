"""Rendering: numbers, footnoted reasons, the paper's rows labelled and sourced; the paper values file itself."""

from __future__ import annotations

from spikevla_cli.report.model import Col, Reason, Row, Table, paper_rows, paper_values
from spikevla_cli.report.render import latex, markdown, number, tex_document, tex_escape
from tests.report.helpers import tex_problems

COLS = [
    Col("sr", "SR ↑", r"SR $\uparrow$", ("sr",), 100.0, 2, "R2R"),
    Col("energy_j", "Eng(J) ↓", "Eng(J)", ("energy_j",)),
]


def _table() -> Table:
    rows = [
        Row("oracle", {"sr": 100.0, "energy_j": Reason("n/a (no model)")}),
        Row(
            "SpikeVLA",
            {"sr": Reason("needs the VLA (finetune)"), "energy_j": Reason("needs the VLA (finetune)")},
        ),
        Row("VLA_tiny", {"sr": 12.5, "energy_j": Reason("n/a (no model)")}),
    ]
    paper = [Row("NaVILA", {"sr": 53.9, "energy_j": 141.25}, paper=True)]
    return Table("t", "tab:t", "a table", "Method", COLS, rows, paper, "SpikeVLA paper, Table tab:t")


def test_number_keeps_small_values_visible() -> None:
    assert number(53.9, 2) == "53.90"
    assert number(2e-7, 4) == "2e-07" and number(0.0, 2) == "0.00" and number(1234.5678, 2) == "1234.57"


def test_markdown_footnotes_each_reason_once_and_labels_paper_rows() -> None:
    md = markdown(_table())
    assert "| **oracle** | 100.00 | (a) |" in md and "| **SpikeVLA** | (b) | (b) |" in md
    assert "(a) n/a (no model)" in md and "(b) needs the VLA (finetune)" in md and md.count("(a) n/a") == 1
    assert "| *paper: NaVILA* | 53.90 | 141.25 |" in md and "SpikeVLA paper, Table tab:t" in md
    off = markdown(_table(), paper=False)
    assert "NaVILA" not in off and "paper" not in off


def test_latex_groups_escapes_and_separates_the_paper_block() -> None:
    tex = latex(_table())
    assert r"\multicolumn{1}{c}{R2R}" in tex and r"VLA\_tiny & 12.50 & (a) \\" in tex
    ours, published = tex.split(r"\emph{paper (published)", 1)
    assert "NaVILA" not in ours and r"paper: NaVILA & 53.90 & 141.25 \\" in published
    assert tex_escape("a_b 50% #1 µJ") == r"a\_b 50\% \#1 \textmu J"
    assert tex_escape("≤ 5 – 6 ↓") == r"$\le$ 5 -- 6 $\downarrow$"  # no non-ASCII reaches pdflatex


def test_paper_values_cite_their_table_and_match_the_paper() -> None:
    values = paper_values()
    for key, block in values.items():
        assert "tab:" in block["source"], key
        assert all(len(row) == len(block["columns"]) for row in block["rows"]), key
    navila = {r.label: r for r in paper_rows("table1")[0]}["NaVILA"]
    assert navila.cells == {"ne": 5.28, "os": 61.5, "sr": 53.9, "spl": 49.3, "mem_mb": 16119.98, "energy_j": 141.25,
                            "ace": 3930.21}  # fmt: skip
    assert values["ann2sn"]["rows"][-1] == [16, 0.1237, 0.2072, 0.3034, 11.15]
    t5 = {r.label: r for r in paper_rows("action_ablation_T")[0]}["T=5"]
    assert (t5.cells["energy_uj"], t5.cells["ace"]) == (0.31, 5.53)  # the paper's Spike-A T=5 energy pair
    assert (
        "ace" not in {r.label: r for r in paper_rows("table1")[0]}["CMA"].cells
    )  # "-" in the paper stays empty


def test_tex_check_accepts_the_rendered_table_and_catches_what_breaks_pdflatex() -> None:
    doc = tex_document([latex(_table())], "a report")
    assert tex_problems(doc) == []
    assert any("unescaped special" in p for p in tex_problems(doc.replace(r"VLA\_tiny", "VLA_tiny")))
    assert any("never closed" in p for p in tex_problems(doc.replace(r"\end{tabular}", "")))
    assert any("non-ASCII" in p for p in tex_problems(doc.replace("a report", "a report ↓")))
    assert any(
        "cells in a 3-column" in p for p in tex_problems(doc.replace(r"12.50 & (a)", "12.50 & (a) & x"))
    )
