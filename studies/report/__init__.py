"""The paper study's report (reports/paper.md): load (tables and curves), checks (verdicts),
plot (figures in the paper's axes), write (markdown). Entry: studies/paper_report.py."""
